// The plan as the operator follows it: a summary, then per step the cube at the
// attitude before the turn with the turn drawn on it, and when it starts, how long it
// takes (planned, and as the log has it), the face down after it and what the planner
// predicted. A replayed log followed no plan: the pages show the path made instead
// (log_path.h), each motion with the pose after it as an outline, and the analysis of
// that path as the prediction.
#include <QPainter>

#include "imucal/io/plan_steps_reader.h"
#include "imucal/model/units.h"
#include "imucal/widgets/cube_painter.h"
#include "imucal/widgets/display_text.h"
#include "report/report_sections.h"
#include "report/report_text.h"
#include "report/report_verdict.h"

namespace imucal::report {

namespace {

constexpr double kGridTopMm = 24.0;   // below the page's heading and summary
constexpr double kCaptionMm = 21.0;   // six lines of caption text under each cube

/// How many of the terms the prediction `observability` puts at their target.
QString predictedText(const ReportInput& input, const TermVector& observability) {
  const Verdict verdict = verdictOf(observability, PlanTarget(input.spec));
  return Report::tr("%1 of %2 terms at target").arg(verdict.atTarget.size()).arg(input.spec.termCount());
}

QString pathSummaryText(const ReportInput& input) {
  const LogPath& path = *input.logPath;
  const QLocale& locale = input.locale;
  return Report::tr("The path made, as found in the log (no plan was followed): %1 between still poses, %2 from the "
                    "filter's start at t = %3 (the first still period of %4); still %5 at the start and %6 at the "
                    "end. Predicted by the analysis of this path: %7.")
      .arg(widgets::countText(int(path.motions.size()), Report::tr("%1 motion"), Report::tr("%1 motions")),
           secondsText(path.duration(), locale), secondsText(path.startTime, locale),
           secondsText(input.spec.filter.startStill, locale), secondsText(path.initialStill, locale),
           secondsText(path.finalStill(), locale), predictedText(input, input.plan.finalObservability));
}

QString summaryText(const ReportInput& input) {
  if (input.logPath) return pathSummaryText(input);
  const Plan& plan = input.plan;
  const QLocale& locale = input.locale;
  QString text = Report::tr("Turns: %1; %2 in all, still %3 before the first and %4 after the last.")
                     .arg(plan.steps.size())
                     .arg(secondsText(plan.totalTime, locale), secondsText(plan.sequence.initialStill, locale),
                          secondsText(plan.sequence.finalStill, locale));
  if (!plan.termination.empty())
    text += QLatin1Char(' ') + Report::tr("The planner stopped at: %1.").arg(QString::fromStdString(plan.termination));
  if (input.planPredicted)
    text += QLatin1Char(' ') + Report::tr("Predicted at the end: %1.").arg(predictedText(input, plan.finalObservability));
  return text;
}

/// What the path predicts after step `index`: how many terms at target, and the lowest.
QStringList predictionLines(const ReportInput& input, const TermVector& observability) {
  int lowest = 0;
  observability.head(input.spec.termCount()).minCoeff(&lowest);
  const Verdict verdict = verdictOf(observability, PlanTarget(input.spec));
  return {Report::tr("predicted: %1 of %2 at target").arg(verdict.atTarget.size()).arg(input.spec.termCount()),
          Report::tr("lowest: %1 %2").arg(termName(lowest), observabilityText(observability(lowest), input.locale))};
}

QStringList pathCaptionLines(const ReportInput& input, int index) {
  const LogMotion& motion = input.logPath->motions[std::size_t(index)];
  const QLocale& locale = input.locale;
  const long degrees = std::lround(motion.angle / units::kDeg);
  QStringList lines;
  lines << (motion.aboutBodyAxis() ? Report::tr("Turn %1: %2° about %3").arg(index + 1).arg(degrees).arg(
                                         widgets::axisText(motion.nearestAxis))
                                   : Report::tr("Turn %1: %2° about an oblique axis").arg(index + 1).arg(degrees));
  lines << Report::tr("at %1: turning %2, then still %3")
               .arg(secondsText(motion.start, locale), secondsText(motion.end - motion.start, locale),
                    secondsText(motion.rest, locale));
  lines << (motion.onFace ? Report::tr("then %1 down").arg(widgets::axisText(motion.downAfter))
                          : Report::tr("then on no face (a free pose)"));
  lines << predictionLines(input, input.plan.steps[std::size_t(index)].observability);
  return lines;
}

QStringList captionLines(const ReportInput& input, int index) {
  if (input.logPath) return pathCaptionLines(input, index);
  const PlannedStep& step = input.plan.steps[std::size_t(index)];
  const QLocale& locale = input.locale;
  QStringList lines;
  // The instruction here and not in the picture, where it scaled down to 6 pt.
  lines << Report::tr("Step %1: rotate %2° about %3")
               .arg(index + 1)
               .arg(std::lround(step.turn.angle / units::kDeg))
               .arg(widgets::axisText(step.turn.axis));
  lines << Report::tr("at %1: turn %2, still %3")
               .arg(secondsText(step.start, locale), secondsText(step.turn.duration(), locale),
                    secondsText(step.turn.dwell, locale));
  // Beside the plan, what the operator did: the turns the filter found in the log, when
  // they match the plan's one to one (else the notes page warns of the count).
  if (input.run.turns.size() == input.plan.steps.size()) {
    const auto& [start, end] = input.run.turns[std::size_t(index)];
    lines << Report::tr("actual: at %1, turn %2").arg(secondsText(start, locale), secondsText(end - start, locale));
  }
  // Six lines fit: a step planned as the session went says so on a short one.
  lines << (step.replanned ? Report::tr("then %1 down · re-planned") : Report::tr("then %1 down"))
               .arg(widgets::axisText(step.downAfter));
  if (input.planPredicted) lines << predictionLines(input, step.observability);
  return lines;
}

void paintStep(ReportCanvas& canvas, const ReportInput& input, int index, const Quaternion& before,
               const Quaternion& after, const QRectF& cell) {
  const PlannedStep& step = input.plan.steps[std::size_t(index)];
  QPainter& painter = canvas.painter();
  painter.save();
  painter.setPen(QPen(QColor(150, 150, 150), canvas.mm(0.15)));
  painter.setBrush(Qt::white);
  painter.drawRect(cell);
  widgets::CubeScene scene;
  scene.attitude = before;
  // A log's motion: the arrow where it turned about a body axis, and the pose it ended in.
  const LogMotion* motion = input.logPath ? &input.logPath->motions[std::size_t(index)] : nullptr;
  if (!motion || motion->aboutBodyAxis()) scene.nextTurn = widgets::TurnArrow{step.turn.axis, step.turn.angle};
  if (motion) scene.outline = after;
  const QRectF cube(cell.left(), cell.top(), cell.width(), cell.height() - canvas.mm(kCaptionMm));
  widgets::paintCube(painter, cube, scene);
  painter.setFont(canvas.font(TextStyle::Caption));
  painter.setPen(QColor(20, 20, 20));
  const QRectF caption(cell.left() + canvas.mm(2.0), cube.bottom(), cell.width() - canvas.mm(4.0),
                       canvas.mm(kCaptionMm - 1.0));
  painter.drawText(caption, Qt::AlignLeft | Qt::AlignVCenter | Qt::TextWordWrap,
                   captionLines(input, index).join(QLatin1Char('\n')));
  painter.restore();
}

}  // namespace

void paintPlanPages(ReportCanvas& canvas, const ReportInput& input) {
  const int steps = int(input.plan.steps.size());
  const std::vector<Quaternion> attitudes = input.logPath ? input.logPath->attitudes()
                                                          : nominalAttitudes(input.plan.sequence, input.spec.site.heading);
  const int pages = std::max(1, (steps + kPlanStepsPerPage - 1) / kPlanStepsPerPage);
  for (int page = 0; page < pages; ++page) {
    canvas.newPage();
    const int first = page * kPlanStepsPerPage;
    const int last = std::min(steps, first + kPlanStepsPerPage);
    if (input.logPath)
      canvas.heading(steps == 0 ? Report::tr("The path made")
                                : Report::tr("The path made: turns %1 to %2 of %3").arg(first + 1).arg(last).arg(steps));
    else
      canvas.heading(steps == 0 ? Report::tr("Plan")
                                : Report::tr("Plan: steps %1 to %2 of %3").arg(first + 1).arg(last).arg(steps));
    canvas.paragraph(page == 0 ? summaryText(input) : Report::tr("(continued)"), TextStyle::Body);
    const QRectF body = canvas.body();
    const double top = body.top() + canvas.mm(kGridTopMm);
    const double width = body.width() / kPlanColumns, height = (body.bottom() - top) / kPlanRows;
    for (int k = first; k < last; ++k) {
      const int slot = k - first;
      const QRectF cell(body.left() + (slot % kPlanColumns) * width, top + (slot / kPlanColumns) * height, width,
                        height);
      paintStep(canvas, input, k, attitudes[std::size_t(k)], attitudes[std::size_t(k) + 1],
                cell.adjusted(canvas.mm(1.0), canvas.mm(1.0), -canvas.mm(1.0), -canvas.mm(1.0)));
    }
    canvas.setY(body.bottom());
  }
}

}  // namespace imucal::report
