#pragma once
// The groups the estimate plots show, as the paper's Figs. 5-8: gyro bias, scale
// factor and non-orthogonality, then the same for the accelerometers; a seventh, the
// gyro's g-sensitivity, where the model has it.

#include <array>
#include <vector>

#include <QString>

namespace imucal::widgets {

enum class TermGroup {
  GyroBias,
  GyroScaleFactor,
  GyroNonOrthogonality,
  AccelBias,
  AccelScaleFactor,
  AccelNonOrthogonality,
  GSensitivity
};

inline constexpr std::array<TermGroup, 7> kTermGroups = {
    TermGroup::GyroBias,  TermGroup::GyroScaleFactor,  TermGroup::GyroNonOrthogonality,
    TermGroup::AccelBias, TermGroup::AccelScaleFactor, TermGroup::AccelNonOrthogonality,
    TermGroup::GSensitivity};

/// The groups of a model of `termCount` terms: the first six, or all seven with G.
std::vector<TermGroup> termGroupsOf(int termCount);

/// The group of a term (index in state order, error_model.h).
TermGroup termGroup(int term);
/// The terms of a group, in state order.
std::vector<int> termsOf(TermGroup group);
/// "Gyro bias", ..., translated.
QString termGroupTitle(TermGroup group);

}  // namespace imucal::widgets
