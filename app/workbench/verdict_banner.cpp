#include "workbench/verdict_banner.h"

#include <algorithm>

#include "imucal/widgets/display_text.h"
#include "workbench/result_table_model.h"

namespace imucal::workbench {

namespace {

constexpr double kFontScale = 1.3;  ///< the banner's type over the default

/// Background and text colour of each tone.
QString styleOf(VerdictBanner::Tone tone) {
  const char* colours = "background-color: #e8e8e8; color: #202020;";
  switch (tone) {
    case VerdictBanner::Tone::Good: colours = "background-color: #d6efd6; color: #1b5e20;"; break;
    case VerdictBanner::Tone::Warning: colours = "background-color: #ffedc2; color: #7a4a00;"; break;
    case VerdictBanner::Tone::Bad: colours = "background-color: #ffd5d5; color: #b00000;"; break;
    case VerdictBanner::Tone::Neutral: break;
  }
  return QStringLiteral("QLabel { %1 padding: 3px 8px; }").arg(QLatin1String(colours));
}

QString namesOf(const std::vector<int>& terms) {
  QStringList names;
  for (int i : terms) names << widgets::termName(i);
  return names.join(QStringLiteral(", "));
}

/// The terms short of their target, the furthest below first.
std::vector<int> shortOfTarget(const ResultTableModel& table, const report::Verdict& verdict) {
  std::vector<int> terms = verdict.belowTarget;
  terms.insert(terms.end(), verdict.notObservable.begin(), verdict.notObservable.end());
  std::stable_sort(terms.begin(), terms.end(),
                   [&](int a, int b) { return table.targetShare(a) < table.targetShare(b); });
  return terms;
}

}  // namespace

VerdictBanner::VerdictBanner(QWidget* parent) : QLabel(parent) {
  QFont large = font();
  large.setPointSizeF(large.pointSizeF() * kFontScale);
  large.setBold(true);
  setFont(large);
  setWordWrap(true);
  setTextFormat(Qt::PlainText);
  showEmpty();
}

void VerdictBanner::showEmpty() { display(Tone::Neutral, tr("No results yet"), {}); }

void VerdictBanner::showLive(const ResultTableModel& table) {
  const report::Verdict verdict = table.verdict();
  const std::vector<int> shortfall = shortOfTarget(table, verdict);
  QString text = tr("Running: %1 of %2 terms at target").arg(verdict.atTarget.size()).arg(table.rowCount());
  if (!shortfall.empty()) text = tr("%1, weakest %2").arg(text, widgets::termName(shortfall.front()));
  QStringList clauses;
  if (!table.beyondTruth().empty()) clauses << tr("beyond 3σ of truth: %1").arg(namesOf(table.beyondTruth()));
  display(Tone::Neutral, text, clauses);
}

void VerdictBanner::showResult(const ResultTableModel& table, const UnitCalibration& calibration, bool partial) {
  const report::Verdict verdict = table.verdict();
  const std::vector<int> shortfall = shortOfTarget(table, verdict);
  const int terms = table.rowCount();
  const bool mismatch = calibration.check.mismatch();
  QStringList details;
  if (!shortfall.empty()) details << tr("Below target: %1").arg(namesOf(shortfall));
  for (const std::string& finding : calibration.check.findings) details << QString::fromStdString(finding);
  QStringList clauses;
  if (partial) clauses << tr("partial: the session was stopped before the plan's end");
  if (!table.beyondTruth().empty()) clauses << tr("beyond 3σ of truth: %1").arg(namesOf(table.beyondTruth()));
  const QString detailText = details.join(QLatin1Char('\n'));

  if (calibration.run.failed) {
    display(Tone::Bad, tr("Not calibrated: the filter diverged"), {}, detailText);
  } else if (!calibration.converged) {
    const double last = calibration.passes.empty() ? 0.0 : calibration.passes.back().largestChange();
    display(Tone::Bad,
            tr("Not converged: the passes reached no fixed point (the last moved a term by %1 σ)")
                .arg(widgets::fixedText(last, 2)),
            clauses, detailText);
  } else if (!shortfall.empty()) {
    if (mismatch) clauses.prepend(tr("the model does not fit"));
    display(Tone::Bad,
            tr("Not calibrated: %1 of %2 terms below target, weakest %3")
                .arg(shortfall.size())
                .arg(terms)
                .arg(widgets::termName(shortfall.front())),
            clauses, detailText);
  } else if (mismatch) {
    display(Tone::Warning,
            tr("Model does not fit: every σ inflated by %1; %2 of %3 terms at target")
                .arg(widgets::fixedText(calibration.check.inflation, 2))
                .arg(verdict.atTarget.size())
                .arg(terms),
            clauses, detailText);
  } else {
    display(clauses.isEmpty() ? Tone::Good : Tone::Warning,
            tr("Calibrated: %1 of %2 terms at target").arg(verdict.atTarget.size()).arg(terms), clauses,
            detailText);
  }
}

void VerdictBanner::display(Tone tone, QString text, const QStringList& clauses, const QString& details) {
  headline_ = text;
  for (const QString& clause : clauses) text = tr("%1; %2").arg(text, clause);
  tone_ = tone;
  setStyleSheet(styleOf(tone));
  setText(text);
  setToolTip(details);
}

}  // namespace imucal::workbench
