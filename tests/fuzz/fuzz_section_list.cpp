// libFuzzer target: the section list reader (sixpos --sections). Accepted ranges are
// in order (first <= last).
#include <cstdint>

#include "fuzz_support.h"
#include "imucal/io/section_list_json.h"

using namespace imucal;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string in = fuzz::scratchPath("sections.json");
  fuzz::writeInput(in, data, size);
  SixPositionSections sections;
  if (!fuzz::accepts(in, [&] { sections = io::readSectionList(in); })) return 0;
  for (const auto& pose : sections.poses) fuzz::require(!pose || pose->first <= pose->last, "a pose range backward");
  for (const auto& turn : sections.turns) fuzz::require(!turn || turn->first <= turn->last, "a turn range backward");
  return 0;
}
