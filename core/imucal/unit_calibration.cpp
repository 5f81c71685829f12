#include "imucal/unit_calibration.h"

#include <cmath>
#include <cstdio>

#include <Eigen/LU>

namespace imucal {

namespace {

std::string number(double v, const char* format) {
  char text[48];
  std::snprintf(text, sizeof text, format, v);
  return text;
}

/// One filter pass over the samples from `first`, compensated with `terms`.
/// One filter pass over the samples from `first`, compensated with `terms`, with the
/// prior of the raw unit's terms `prior` expressed as residual terms of the compensated
/// unit: compose(terms, r) = terms + J r (composeJacobian), so r = J^-1 (mean - terms),
/// and the sigma carried by J^-1 term by term (J is within a few percent of I).
CalibrationRun runPass(const std::vector<ImuSample>& samples, std::size_t first, const ErrorTerms& terms,
                       const SensorSpec& spec, const TermPrior& prior) {
  const TermMatrix Jinv = composeJacobian(terms).inverse();
  TermPrior residual;
  residual.mean = Jinv * (prior.mean - terms.toVector());
  residual.sigma = (Jinv.cwiseAbs2() * prior.sigma.cwiseAbs2()).cwiseSqrt();
  CalibrationFilter filter(spec, CalibrationFilter::Covariance::Structured, residual);
  for (std::size_t k = first; k < samples.size(); ++k) {
    ImuSample s = samples[k];
    s.gyro = terms.compensateGyro(s.gyro);
    s.accel = terms.compensateAccel(s.accel);
    filter.push(s);
  }
  return finishRun(filter);
}

/// The run's residual estimates as terms of the raw unit: composed with the
/// linearization point, covariance J P J'; the history's sigmas with the diagonal of P
/// only (they are for plots; J is within a few percent of the identity).
void composeRun(CalibrationRun& run, const ErrorTerms& point) {
  const TermMatrix J = composeJacobian(point);
  const TermMatrix J2 = J.cwiseAbs2();
  const auto composeSnapshot = [&](CalibrationSnapshot& s) {
    s.estimate = compose(point, ErrorTerms::fromVector(s.estimate)).toVector();
    s.sigma = (J2 * s.sigma.cwiseAbs2()).cwiseSqrt();
  };
  for (CalibrationSnapshot& s : run.history) composeSnapshot(s);
  run.final.estimate = compose(point, ErrorTerms::fromVector(run.final.estimate)).toVector();
  run.covariance = J * run.covariance * J.transpose();
  run.final.sigma = run.covariance.diagonal().cwiseSqrt();
}

}  // namespace

int CalibrationPass::largestTerm() const {
  int i = 0;
  change.cwiseAbs().maxCoeff(&i);
  return i;
}

std::size_t filterStartIndex(const std::vector<ImuSample>& samples, const SensorSpec& spec) {
  if (samples.size() < 2) return 0;
  const double rate = static_cast<double>(samples.size() - 1) / (samples.back().t - samples.front().t);
  const std::vector<StillPeriod> periods =
      findStillPeriods(samples, StillDetectorConfig::forSpec(spec), rate, spec.filter.startStill);
  return periods.empty() ? 0 : periods.front().first;
}

UnitCalibration calibrateUnit(const std::vector<ImuSample>& samples, const SensorSpec& spec) {
  UnitCalibration result;
  ErrorTerms point;
  std::vector<FilterEvent> stageEvents;
  const double t0 = samples.empty() ? 0.0 : samples.front().t;
  const auto info = [&](const std::string& text) {
    stageEvents.push_back({t0, FilterEvent::Severity::Info, text});
  };

  if (!coarseStageNeeded(spec)) {
    result.coarseNotes.push_back("coarse stage not needed: the spec's prior is within the filter's linear range");
  } else {
    try {
      result.coarse = multiPositionCalibration(samples, spec);
      point = result.coarse->errorTerms();
      result.coarseNotes = result.coarse->notes;
      info("coarse stage: " + std::to_string(result.coarse->poses.size()) + " still poses, " +
           std::to_string(result.coarse->motions.size()) + " motions; |f| - g RMS " +
           number(result.coarse->gravityNormRmsRaw, "%.4f") + " m/s^2 raw, " +
           number(result.coarse->gravityNormRms, "%.5f") + " m/s^2 after");
    } catch (const MultiPositionError& e) {
      result.coarseNotes.push_back(std::string("coarse stage skipped: ") + e.what() +
                                   "; the filter runs on the raw samples, outside its linear range");
      stageEvents.push_back({t0, FilterEvent::Severity::Warning, result.coarseNotes.back()});
    }
  }
  for (const std::string& note : result.coarse ? result.coarse->notes : std::vector<std::string>{})
    stageEvents.push_back({t0, FilterEvent::Severity::Warning, "coarse stage: " + note});

  TermPrior prior{TermVector::Zero(), spec.termPriorSigma()};
  if (result.coarse) {
    prior.mean = result.coarse->terms.value;
    prior.sigma = prior.sigma.cwiseMin(kCoarsePriorFactor * *result.coarse->terms.sigma);
  }
  const std::size_t first = filterStartIndex(samples, spec);
  if (first < samples.size()) result.startTime = samples[first].t;
  if (first > 0)
    info("the filter starts at t = " + number(samples[first].t, "%.2f") +
         " s, the first still period of at least " + number(spec.filter.startStill, "%.1f") +
         " s (filter.start_still_s)");

  for (int pass = 1; pass <= spec.filter.maxPasses; ++pass) {
    CalibrationRun run = runPass(samples, first, point, spec, prior);
    CalibrationPass p;
    p.change = run.final.estimate.cwiseQuotient(run.final.sigma);
    result.passes.push_back(p);
    const ErrorTerms linearization = point;
    point = compose(point, ErrorTerms::fromVector(run.final.estimate));
    composeRun(run, linearization);
    result.run = std::move(run);
    info("pass " + std::to_string(pass) + ": the largest change " + number(p.largestChange(), "%.3f") +
         " sigma (" + std::string(kTermNames[static_cast<std::size_t>(p.largestTerm())]) + ")");
    if (result.run.failed) break;
    if (p.largestChange() < kFixedPointChange) {
      result.converged = true;
      break;
    }
  }
  if (!result.converged && !result.run.failed) {
    const CalibrationPass& last = result.passes.back();
    stageEvents.push_back({t0, FilterEvent::Severity::Warning,
                           "no fixed point within " + std::to_string(spec.filter.maxPasses) +
                               " passes (filter.max_passes): the last pass still moved " +
                               std::string(kTermNames[static_cast<std::size_t>(last.largestTerm())]) + " by " +
                               number(last.largestChange(), "%.2f") + " sigma"});
  }
  result.run.events.insert(result.run.events.begin(), stageEvents.begin(), stageEvents.end());
  return result;
}

}  // namespace imucal
