// What the numbers rest on and what the run flagged: the heading and where it came
// from, the noise inflation while turning, the measurement model, the model options and
// what decided each, the filter's events, turns seen against turns planned, and the
// discrete calibration's notes.
#include <cmath>

#include "imucal/model/earth.h"
#include "imucal/model/units.h"
#include "imucal/widgets/display_text.h"
#include "imucal/widgets/spec_fields.h"
#include "report/report_sections.h"
#include "report/report_text.h"
#include "report/report_verdict.h"

namespace imucal::report {

namespace {

QString severityText(FilterEvent::Severity severity) {
  switch (severity) {
    case FilterEvent::Severity::Info: return Report::tr("Info");
    case FilterEvent::Severity::Warning: return Report::tr("WARNING");
    case FilterEvent::Severity::Error: break;
  }
  return Report::tr("ERROR");
}

/// The heading: where the start-up took it from (the filter's levelling event says so), and
/// what an error in it does to the gyro biases (DESIGN.md section 5: a heading error
/// delta misplaces the horizontal Earth rate W cos L by W cos L * delta).
void paintHeading(ReportCanvas& canvas, const ReportInput& input) {
  const QLocale& locale = input.locale;
  canvas.paragraph(Report::tr("Heading and levelling"), TextStyle::TableHeader);
  for (const FilterEvent& e : input.run.events)
    if (e.severity == FilterEvent::Severity::Info && e.message.find("levelled from") != std::string::npos) {
      canvas.paragraph(Report::tr("Start-up: %1").arg(QString::fromStdString(e.message)), TextStyle::Body, 3.0);
      break;
    }
  const double sigma = input.spec.filter.attitudeSigma(2);
  const double misplaced = earth::kEarthRate * std::cos(input.spec.site.latitude) * sigma;
  canvas.paragraph(Report::tr("Where the heading comes from the spec (site.heading_deg), its 1σ of %1 arcmin "
                              "(filter.attitude_sigma_arcmin, third value) misplaces the horizontal Earth rate by "
                              "%2 °/h at this latitude; the gyro biases carry that in their sigma only if the "
                              "heading really is that good.")
                       .arg(specNumberText(units::fromSi(sigma, *units::unitByKey("arcmin")), locale),
                            widgets::significantText(misplaced / units::kDegPerHour, 2, locale)),
                   TextStyle::Body, 3.0);
}

void paintMeasurementModel(ReportCanvas& canvas, const ReportInput& input) {
  const QLocale& locale = input.locale;
  const FilterSpec& filter = input.spec.filter;
  canvas.paragraph(Report::tr("Measurement model"), TextStyle::TableHeader);
  canvas.paragraph(Report::tr("Zero-velocity and zero-position-change updates with 1σ %1 m/s and %2 m, %3 per "
                              "second; the filter started from the first %4 still.")
                       .arg(specNumberText(filter.zuptSigma, locale), specNumberText(filter.positionSigma, locale),
                            specNumberText(filter.updateRate, locale),
                            secondsText(filter.startStill, locale)),
                   TextStyle::Body, 3.0);
  const QString warning = reportWarnings(input).turning;
  canvas.paragraph(warning.isEmpty() ? Report::tr("While the unit turned, these sigmas were multiplied by %1 "
                                                  "(filter.turning_sigma_factor): a hand turn moves the sensor a few "
                                                  "cm and it sees centripetal acceleration.")
                                           .arg(specNumberText(filter.turningSigmaFactor, locale))
                                     : warning,
                   TextStyle::Body, 3.0);
}

/// What the log decided of each model option (DESIGN.md section 13), and what the spec
/// set itself: the option by its field's name, on or off with the value in force, and the
/// evidence of the test.
void paintModelOptions(ReportCanvas& canvas, const ReportInput& input) {
  const std::vector<ModelDecision>& decisions = input.stages.decisions;
  if (decisions.empty()) return;  // a result written before the options were decided
  canvas.paragraph(Report::tr("Model options"), TextStyle::TableHeader);
  for (const ModelDecision& d : decisions) {
    QString state = d.on ? Report::tr("on") : Report::tr("off");
    if (d.on && !d.value.empty()) state = Report::tr("%1, %2").arg(state, QString::fromStdString(d.value));
    const QString origin = d.automatic ? Report::tr("decided from the log") : Report::tr("from the spec");
    canvas.paragraph(Report::tr("%1: %2 (%3)").arg(widgets::specFieldName(d.key), state, origin), TextStyle::Body, 3.0);
    canvas.paragraph(widgets::withFieldNames(QString::fromStdString(d.evidence)), TextStyle::Small, 8.0);
  }
}

void paintEvents(ReportCanvas& canvas, const ReportInput& input) {
  canvas.paragraph(Report::tr("What the filter reported"), TextStyle::TableHeader);
  for (const FilterEvent& e : input.run.events)
    canvas.paragraph(Report::tr("%1: %2").arg(severityText(e.severity), QString::fromStdString(e.message)),
                     TextStyle::Body, 3.0);
  const ReportWarnings warnings = reportWarnings(input);
  for (const QString& warning : {warnings.turns, warnings.notObservable})
    if (!warning.isEmpty()) canvas.paragraph(warning, TextStyle::Body, 3.0);
}

void paintDiscreteNotes(ReportCanvas& canvas, const ReportInput& input) {
  if (!input.discrete || input.discrete->notes.empty()) return;
  canvas.paragraph(Report::tr("Six-position calibration"), TextStyle::TableHeader);
  for (const std::string& note : input.discrete->notes)
    canvas.paragraph(QString::fromStdString(note), TextStyle::Body, 3.0);
}

}  // namespace

ReportWarnings reportWarnings(const ReportInput& input) {
  ReportWarnings w;
  // A simulated unit without hand motion turns as on a turntable, as the factor 1 models.
  const HandMotionSpec& hand = input.spec.handMotion;
  const bool turntableLike = input.truth && hand.axisError == 0.0 && hand.rateUnevenness == 0.0 &&
                             hand.leverArm.isZero() && hand.carry == 0.0;
  if (input.spec.filter.turningSigmaFactor <= 1.0 && !turntableLike)
    w.turning = Report::tr("WARNING: no noise inflation while turning (filter.turning_sigma_factor = %1): the model "
                           "treats every turn as a rigid rotation in place, as on a turntable; a hand turn is not "
                           "one.")
                    .arg(specNumberText(input.spec.filter.turningSigmaFactor, input.locale));
  // A log's path is what the unit did: there is no plan to miss.
  const std::size_t planned = input.plan.steps.size(), seen = input.run.turns.size();
  if (planned != seen && !input.logPath)
    w.turns = Report::tr("WARNING: the filter saw %1 where the plan has %2.")
                  .arg(widgets::countText(int(seen), Report::tr("%1 turn"), Report::tr("%1 turns")))
                  .arg(planned);
  const Verdict verdict = resultVerdict(input.run.final.observability, input.stages.inflation, PlanTarget(input.spec));
  if (!verdict.notObservable.empty()) {
    QStringList names;
    for (const int i : verdict.notObservable) names << termName(i);
    w.notObservable = Report::tr("WARNING: not observable in this log, their estimates stay near the prior: %1.")
                          .arg(names.join(QStringLiteral(", ")));
  }
  return w;
}

void paintNotesPages(ReportCanvas& canvas, const ReportInput& input) {
  canvas.newPage();
  canvas.heading(Report::tr("Assumptions and warnings"));
  paintHeading(canvas, input);
  canvas.skip(2.0);
  paintMeasurementModel(canvas, input);
  canvas.skip(2.0);
  paintModelOptions(canvas, input);
  canvas.skip(2.0);
  paintEvents(canvas, input);
  canvas.skip(2.0);
  paintDiscreteNotes(canvas, input);
  if (input.truth)
    canvas.paragraph(Report::tr("The truth columns come from a simulation: the terms the simulator was given."),
                     TextStyle::Small);
}

}  // namespace imucal::report
