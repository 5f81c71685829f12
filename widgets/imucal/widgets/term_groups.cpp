#include "imucal/widgets/term_groups.h"

#include <QCoreApplication>

#include "imucal/model/error_model.h"

namespace imucal::widgets {

namespace {

/// Gyro terms: Bg (0-2) and dKg (6-14); the others are the accelerometers'.
bool isGyroTerm(int term) { return term < 3 || (term >= 6 && term < 15); }

}  // namespace

TermGroup termGroup(int term) {
  const bool gyro = isGyroTerm(term);
  switch (termKind(term)) {
    case TermKind::GyroBias: return TermGroup::GyroBias;
    case TermKind::AccelBias: return TermGroup::AccelBias;
    case TermKind::ScaleFactor: return gyro ? TermGroup::GyroScaleFactor : TermGroup::AccelScaleFactor;
    case TermKind::GSensitivity: return TermGroup::GSensitivity;
    case TermKind::NonOrthogonality: break;
  }
  return gyro ? TermGroup::GyroNonOrthogonality : TermGroup::AccelNonOrthogonality;
}

std::vector<TermGroup> termGroupsOf(int termCount) {
  std::vector<TermGroup> groups(kTermGroups.begin(), kTermGroups.end());
  if (termCount < kTermCount) groups.pop_back();
  return groups;
}

std::vector<int> termsOf(TermGroup group) {
  std::vector<int> terms;
  for (int term = 0; term < kTermCount; ++term)
    if (termGroup(term) == group) terms.push_back(term);
  return terms;
}

QString termGroupTitle(TermGroup group) {
  switch (group) {
    case TermGroup::GyroBias: return QCoreApplication::translate("imucal::widgets::TermGroup", "Gyro bias");
    case TermGroup::GyroScaleFactor:
      return QCoreApplication::translate("imucal::widgets::TermGroup", "Gyro scale factor");
    case TermGroup::GyroNonOrthogonality:
      return QCoreApplication::translate("imucal::widgets::TermGroup", "Gyro non-orthogonality");
    case TermGroup::AccelBias:
      return QCoreApplication::translate("imucal::widgets::TermGroup", "Accelerometer bias");
    case TermGroup::AccelScaleFactor:
      return QCoreApplication::translate("imucal::widgets::TermGroup", "Accelerometer scale factor");
    case TermGroup::GSensitivity:
      return QCoreApplication::translate("imucal::widgets::TermGroup", "Gyro g-sensitivity");
    case TermGroup::AccelNonOrthogonality: break;
  }
  return QCoreApplication::translate("imucal::widgets::TermGroup", "Accelerometer non-orthogonality");
}

}  // namespace imucal::widgets
