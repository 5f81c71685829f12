#pragma once
// The reasons validateSpec() (core/imucal/model/sensor_spec.cpp) gives, marked for translation
// in the context "imucal::SpecProblem": core has no Qt, so the panel translates them.
// Keep the list in step with validateSpec; test_spec_panel checks that every reason it
// gives is here.

#include <vector>

namespace imucal::widgets {

/// The English reasons, as validateSpec writes them.
const std::vector<const char*>& specProblemTexts();

}  // namespace imucal::widgets
