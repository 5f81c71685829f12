#include "imucal/calibration/unit_calibration.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <Eigen/LU>

#include "imucal/model/number_text.h"

namespace imucal {

namespace {

/// One filter pass over the samples from `first`, compensated with `terms` (clipped gyro
/// readings left at full scale, for the filter to see), with the prior of the raw unit's
/// terms `prior`.
CalibrationRun runPass(const std::vector<ImuSample>& samples, std::size_t first, const ErrorTerms& terms,
                       const SensorSpec& spec, const TermPrior& prior) {
  CalibrationFilter filter(spec, CalibrationFilter::Covariance::Structured, residualPrior(prior, terms));
  const SampleCompensation compensate(terms, spec.gyro.range);
  for (std::size_t k = first; k < samples.size(); ++k) filter.push(compensate(samples[k]));
  return finishRun(filter);
}

/// The run's residual estimates as terms of the raw unit: composed with the
/// linearization point, the final covariance J P J'.
void composeRun(CalibrationRun& run, const ErrorTerms& point) {
  const TermMatrix J = composeJacobian(point);
  for (CalibrationSnapshot& s : run.history) composeSnapshot(s, point, J);
  run.final.estimate = compose(point, ErrorTerms::fromVector(run.final.estimate)).toVector();
  run.covariance = J * run.covariance * J.transpose();
  run.final.sigma = run.covariance.diagonal().cwiseSqrt();
}

}  // namespace

TermPrior unitPrior(const SensorSpec& spec, const MultiPositionResult* coarse) {
  TermPrior prior{TermVector::Zero(), spec.termPriorSigma()};
  if (coarse) {
    prior.mean = coarse->terms.value;
    prior.sigma = prior.sigma.cwiseMin(kCoarsePriorFactor * *coarse->terms.sigma);
  }
  return prior;
}

TermPrior residualPrior(const TermPrior& prior, const ErrorTerms& point) {
  const TermMatrix Jinv = composeJacobian(point).inverse();
  TermPrior residual;
  residual.mean = Jinv * (prior.mean - point.toVector());
  residual.sigma = (Jinv.cwiseAbs2() * prior.sigma.cwiseAbs2()).cwiseSqrt();
  return residual;
}

void composeSnapshot(CalibrationSnapshot& snapshot, const ErrorTerms& point, const TermMatrix& J) {
  snapshot.estimate = compose(point, ErrorTerms::fromVector(snapshot.estimate)).toVector();
  snapshot.sigma = (J.cwiseAbs2() * snapshot.sigma.cwiseAbs2()).cwiseSqrt();
}

int CalibrationPass::largestTerm() const {
  int i = 0;
  change.cwiseAbs().maxCoeff(&i);
  return i;
}

double nextStep(const std::vector<CalibrationPass>& passes, double step) {
  if (passes.size() < 3) return step;  // the first pass's change is beyond the linear range
  const int term = passes.back().largestTerm();
  const double ratio = passes.back().change(term) / passes[passes.size() - 2].change(term);
  // Near the fixed point a pass with step s moves the error e of a term of gain a to
  // (1 - s a) e: the ratio of the last two changes is 1 - s a, and s / (1 - ratio) is the
  // step that would have landed on the fixed point (the secant on a). Taken where the
  // passes oscillate (ratio -0.3 or below) or creep (0.3 to 1); a faster pass keeps it.
  // Passes that start at their point (CalibrationFilter::start) oscillate at about -0.45
  // on the real sessions, where their changes halve each pass: the secant ends that in one.
  if (ratio >= 1.0 || (ratio > -0.3 && ratio < 0.3)) return step;
  return std::clamp(step / (1.0 - ratio), kSmallestStep, kLargestStep);
}

CalibrationStages stagesOf(const UnitCalibration& calibration) {
  CalibrationStages stages;
  if (calibration.coarse)
    stages.coarse = calibration.coarse->accelMethod == AccelCoarseMethod::GravityNorm ? "gravity norm" : "face vectors";
  else if (calibration.coarseStage == UnitCalibration::Coarse::Skipped)
    stages.coarse = "skipped";
  stages.coarseNotes = calibration.coarseNotes;
  stages.passes = static_cast<int>(calibration.passes.size());
  if (!calibration.passes.empty()) stages.lastChange = calibration.passes.back().largestChange();
  stages.converged = calibration.converged;
  stages.inflation = calibration.check.inflation;
  stages.findings = calibration.check.findings;
  stages.decisions = calibration.decisions;
  return stages;
}

std::size_t filterStartIndex(const std::vector<ImuSample>& samples, const SensorSpec& spec) {
  return filterStartPeriod(samples, spec).first;
}

StillPeriod filterStartPeriod(const std::vector<ImuSample>& samples, const SensorSpec& spec) {
  const std::string needed = "the filter needs a still period of at least " + numberText(spec.filter.startStill, "%.1f") +
                             " s (filter.start_still_s) to start from";
  if (samples.size() < 2) throw CalibrationInputError(needed + ", and the log holds fewer than two samples");
  const double rate = static_cast<double>(samples.size() - 1) / (samples.back().t - samples.front().t);
  const std::vector<StillPeriod> periods = findStillPeriods(samples, StillDetectorConfig::forSpec(spec), rate, 0.0);
  const StillPeriod* longest = nullptr;
  for (const StillPeriod& p : periods) {
    if (p.endTime - p.startTime >= spec.filter.startStill) return p;
    if (!longest || p.endTime - p.startTime > longest->endTime - longest->startTime) longest = &p;
  }
  if (!longest) throw CalibrationInputError(needed + ", and the unit is never still in the log");
  throw CalibrationInputError(needed + "; the longest in the log is " +
                              numberText(longest->endTime - longest->startTime, "%.2f") + " s, from t = " +
                              numberText(longest->startTime, "%.2f") + " s");
}

namespace {

/// Events of the stages, all at the log's first time.
class StageEvents {
 public:
  explicit StageEvents(double t0) : t0_(t0) {}
  void info(const std::string& text) { events_.push_back({t0_, FilterEvent::Severity::Info, text}); }
  void warning(const std::string& text) { events_.push_back({t0_, FilterEvent::Severity::Warning, text}); }
  const std::vector<FilterEvent>& events() const { return events_; }

 private:
  double t0_;
  std::vector<FilterEvent> events_;
};

/// The coarse stage fitted with the turn closure sized from its own motions (the spec's
/// where not auto), the fit with the closure in force.
MultiPositionResult coarseWithClosure(const std::vector<ImuSample>& samples, SensorSpec& spec,
                                      std::vector<ModelDecision>& decisions) {
  MultiPositionResult coarse;
  decisions.push_back(sizeTurnClosure(spec, [&](const SensorSpec& s) {
    coarse = multiPositionCalibration(samples, s);
    return coarse.motionMisfits;
  }));
  return coarse;
}

/// After the first pass, the turn closure (auto) sized on the pass's accelerometer terms,
/// which turn the poses' gravity directions far less than the coarse stage's (a closure
/// below what those hide still biases the filter's gyro terms; without a coarse stage
/// it is sized here first); the decision replaces the one before. Returns whether the
/// closure in force changed.
bool refineTurnClosure(const std::vector<ImuSample>& samples, const CalibrationRun& run, SensorSpec& spec,
                       std::vector<ModelDecision>& decisions) {
  if (spec.filter.turnClosureSetting != OptionSetting::Auto) return false;
  const double before = spec.filter.turnClosure;
  const ErrorTerms terms = ErrorTerms::fromVector(run.final.estimate);
  const std::vector<MotionMisfit> first = motionMisfitsAt(samples, spec, terms, run.covariance);
  if (first.empty()) return false;  // no poses: the decision before stands
  bool fitted = false;  // `first` is the fit with the closure before
  const ModelDecision closure = sizeTurnClosure(spec, [&](const SensorSpec& s) {
    if (!fitted) {
      fitted = true;
      return first;
    }
    return motionMisfitsAt(samples, s, terms, run.covariance);
  });
  for (ModelDecision& d : decisions)
    if (d.key == closure.key) d = closure;
  const double after = spec.filter.turnClosure;
  return std::abs(after - before) > 0.05 * before || (before == 0.0) != (after == 0.0);
}

/// Whether pass `k`'s change, with the pass before it under the same model, says the
/// passes have reached the fixed point: its largest change below kFixedPointChange, or
/// (the passes shrinking each change by the ratio of the last two, at most a half) what
/// the next passes would still move below it.
bool atFixedPoint(const std::vector<CalibrationPass>& passes, bool sameModelAsBefore) {
  const double last = passes.back().largestChange();
  if (last < kFixedPointChange) return true;
  if (!sameModelAsBefore || passes.size() < 2) return false;
  const double ratio = last / passes[passes.size() - 2].largestChange();
  return ratio < 0.5 && last * ratio / (1.0 - ratio) < kFixedPointChange;
}

/// Step 0: a turn's span rate from the held poses, where the spec leaves it 0
/// (held_poses.h, turnSpanFromHolds).
void sizeTurnSpan(const std::vector<ImuSample>& samples, const std::vector<HeldPose>& poses, SensorSpec& spec,
                  StageEvents& events) {
  if (spec.filter.turnSpanRate > 0.0) return;
  const HoldRateScatter scatter = turnSpanFromHolds(samples, poses, spec);
  spec.filter.turnSpanRate = scatter.span;
  const std::string turn = "a turn (a motion that reaches " + degPerSecondText(turningRateThreshold(spec)) +
                           ") spans its samples above " + degPerSecondText(scatter.span) +
                           " (filter.turn_span_rate_deg_s)";
  events.info(poses.empty() ? turn + ", half its threshold: the log holds no held pose to size it from"
                            : turn + ": twice the largest rate of a held pose's sample about its pose's mean, " +
                                  degPerSecondText(scatter.largest) + ", within 0.5 deg/s and half the threshold");
}

/// Step 1: the coarse stage where the spec needs it; its terms are the first point.
ErrorTerms runCoarseStage(const std::vector<ImuSample>& samples, SensorSpec& spec, UnitCalibration& result,
                          StageEvents& events) {
  if (!coarseStageNeeded(spec)) {  // the turn closure is sized on the first pass (refineTurnClosure)
    result.decisions.push_back(turnClosureUndecided("no motions fitted before the first pass", spec));
    result.coarseNotes.push_back("coarse stage not needed: the spec's prior is within the filter's linear range");
    return {};
  }
  try {
    result.coarse = coarseWithClosure(samples, spec, result.decisions);
  } catch (const MultiPositionError& e) {
    result.decisions.push_back(
        turnClosureUndecided(std::string("no coarse fit of the motions to tell from: ") + e.what(), spec));
    result.coarseStage = UnitCalibration::Coarse::Skipped;
    result.coarseNotes.push_back(std::string("coarse stage skipped: ") + e.what() +
                                 "; the filter runs on the raw samples, outside its linear range");
    events.warning(result.coarseNotes.back());
    return {};
  }
  const MultiPositionResult& coarse = *result.coarse;
  result.coarseStage = UnitCalibration::Coarse::Done;
  result.coarseNotes = coarse.notes;
  events.info("coarse stage: " + std::to_string(coarse.poses.size()) + " still poses, " +
              std::to_string(coarse.motions.size()) + " motions; |f| - g RMS " +
              numberText(coarse.gravityNormRmsRaw, "%.4f") + " m/s^2 raw, " +
              numberText(coarse.gravityNormRms, "%.5f") + " m/s^2 after");
  for (const std::string& note : coarse.notes) events.warning("coarse stage: " + note);
  return coarse.errorTerms();
}

/// "209 (Kayx), 17.2 (Baz), 0.30 (Kgxx)": each pass's largest change in sigmas.
std::string passChanges(const std::vector<CalibrationPass>& passes) {
  std::string text;
  for (const CalibrationPass& p : passes)
    text += (text.empty() ? "" : ", ") + numberText(p.largestChange(), "%.3g") + " (" +
            std::string(kTermNames[static_cast<std::size_t>(p.largestTerm())]) + ")";
  return text;
}

/// Steps 2 and 3: filter passes from `point` to the fixed point (atFixedPoint), the turn
/// closure sized again after the first, the steps damped where the passes oscillate and
/// lengthened where they creep (nextStep).
void runPasses(const std::vector<ImuSample>& samples, std::size_t first, ErrorTerms point, SensorSpec& spec,
               UnitCalibration& result, StageEvents& events) {
  const TermPrior prior = unitPrior(spec, result.coarse ? &*result.coarse : nullptr);
  bool closureChangedAtFirst = false;  // then passes 1 and 2 had different models
  double step = 1.0;
  for (int pass = 1; pass <= spec.filter.maxPasses; ++pass) {
    CalibrationRun run = runPass(samples, first, point, spec, prior);
    CalibrationPass p;
    p.change = inSigmas(run.final.estimate, run.final.sigma);
    result.passes.push_back(p);
    const double stepBefore = step;
    step = nextStep(result.passes, step);
    const ErrorTerms linearization = point;
    point = compose(point, ErrorTerms::fromVector(step * run.final.estimate));
    composeRun(run, linearization);
    result.run = std::move(run);
    events.info("pass " + std::to_string(pass) + ": the largest change " + numberText(p.largestChange(), "%.3f") +
                " sigma (" + std::string(kTermNames[static_cast<std::size_t>(p.largestTerm())]) + ")");
    if (result.run.failed) return;
    const bool modelChanged = pass == 1 && refineTurnClosure(samples, result.run, spec, result.decisions);
    if (!modelChanged && atFixedPoint(result.passes, pass > 2 || !closureChangedAtFirst)) {
      result.converged = true;
      return;
    }
    if (pass == 1) closureChangedAtFirst = modelChanged;
    if (step != stepBefore && pass < spec.filter.maxPasses)
      events.info("pass " + std::to_string(pass + 1) + " takes " + numberText(step, "%.2f") + " of its step" +
                  (step < stepBefore ? " (the passes oscillate)" : " (the passes creep)"));
  }
  // The last pass's result stands, marked: its sigmas do not count how far the passes
  // still move the terms.
  const int passes = spec.filter.maxPasses;
  events.warning("not converged: no fixed point within " + std::to_string(passes) +
                 (passes == 1 ? " pass" : " passes") +
                 " (filter.max_passes); their largest changes, in sigmas: " + passChanges(result.passes) +
                 "; the result is the last pass's, and its sigmas do not count what a further pass would move");
}

/// Step 4: the model checks, and the inflation of every sigma of the run they call for.
void checkAndInflate(const std::vector<ImuSample>& samples, std::size_t first, const SensorSpec& spec,
                     UnitCalibration& result, StageEvents& events) {
  CalibrationRun& run = result.run;
  result.check =
      checkModel(samples, first, ErrorTerms::fromVector(run.final.estimate), run.covariance, run.stillNis, spec);
  const ModelCheck& check = result.check;
  for (const std::string& finding : check.findings) events.warning(finding);
  if (!check.mismatch()) return;
  events.warning("model mismatch: the sigmas are inflated by " + numberText(check.inflation, "%.2f"));
  run.final.sigma *= check.inflation;
  run.covariance *= check.inflation * check.inflation;
  for (CalibrationSnapshot& s : run.history) s.sigma *= check.inflation;
}

}  // namespace

UnitCalibration calibrateUnit(const std::vector<ImuSample>& samples, const SensorSpec& userSpec) {
  UnitCalibration result;
  StageEvents events(samples.empty() ? 0.0 : samples.front().t);
  SensorSpec spec = userSpec;
  const StillPeriod start = filterStartPeriod(samples, spec);
  const MultiPositionOptions poseOptions;
  const std::vector<HeldPose> poses =
      findHeldPoses(samples, spec, poseOptions.minPoseDuration, poseOptions.poseMargin);
  result.decisions = decideFromPoses(samples, start.first, start.last + 1, poses, spec);
  sizeTurnSpan(samples, poses, spec, events);
  const ErrorTerms point = runCoarseStage(samples, spec, result, events);
  const std::size_t first = start.first;
  result.startTime = samples[first].t;
  if (first > 0)
    events.info("the filter starts at t = " + numberText(samples[first].t, "%.2f") +
                " s, the first still period of at least " + numberText(spec.filter.startStill, "%.1f") +
                " s (filter.start_still_s)");
  runPasses(samples, first, point, spec, result, events);
  result.spec = spec;
  for (const ModelDecision& d : result.decisions)
    if (d.automatic) events.info("model option " + d.text());
  if (!result.run.failed) checkAndInflate(samples, first, spec, result, events);
  result.run.events.insert(result.run.events.begin(), events.events().begin(), events.events().end());
  return result;
}

}  // namespace imucal
