// libFuzzer target: the terms file reader (result, truth and discrete files), the
// reader of calibrate's whole result file and that of imucal noise's file, on the same
// input. What each accepts is finite and reads back to the same numbers after writing.
#include <cstdint>

#include "fuzz_support.h"
#include "imucal/io/calibration_result_json.h"
#include "imucal/io/calibration_result_reader.h"
#include "imucal/io/atomic_file.h"
#include "imucal/io/noise_json.h"
#include "imucal/io/terms_json.h"

using namespace imucal;

namespace {

void checkTermsFile(const std::string& in, const std::string& out) {
  io::TermsFile terms;
  if (!fuzz::accepts(in, [&] { terms = io::readTermsFile(in); })) return;
  fuzz::require(terms.value.allFinite() && (!terms.sigma || terms.sigma->allFinite()), "a term that is not finite");
  io::writeTermsFile(out, terms);
  io::TermsFile back;
  fuzz::require(fuzz::accepts(out, [&] { back = io::readTermsFile(out); }), "the terms written back are refused");
  fuzz::require(back.value == terms.value && back.sigma.has_value() == terms.sigma.has_value() &&
                    (!terms.sigma || *back.sigma == *terms.sigma) && back.extra == terms.extra,
                "the terms read back differ");
}

bool finite(const CalibrationSnapshot& s) {
  return std::isfinite(s.t) && s.estimate.allFinite() && s.sigma.allFinite() && s.observability.allFinite();
}

void checkResultFile(const std::string& in, const std::string& out) {
  io::CalibrationResultFile result;
  if (!fuzz::accepts(in, [&] { result = io::readCalibrationResult(in); })) return;
  const CalibrationRun& run = result.run;
  fuzz::require(finite(run.final), "a final estimate that is not finite");
  for (const CalibrationSnapshot& s : run.history) fuzz::require(finite(s), "a history entry that is not finite");
  for (const auto& [start, end] : run.turns)
    fuzz::require(std::isfinite(start) && std::isfinite(end) && start <= end, "a turn that is not finite or backward");
  SensorSpec spec = SensorSpec::defaults();
  spec.name = result.specName;
  UnitCalibration calibration;  // the file's stages beyond the run are not read back here
  calibration.run = run;
  calibration.passes.resize(static_cast<std::size_t>(result.stages.passes));  // at least one, as the reader asks
  calibration.converged = result.stages.converged;
  io::writeCalibrationResult(out, calibration, spec, result.logPath);
  io::CalibrationResultFile back;
  fuzz::require(fuzz::accepts(out, [&] { back = io::readCalibrationResult(out); }), "the result written back is refused");
  fuzz::require(back.run.final.estimate == run.final.estimate && back.run.final.sigma == run.final.sigma &&
                    back.run.history.size() == run.history.size() && back.run.turns == run.turns &&
                    back.run.events.size() == run.events.size() && back.run.failed == run.failed,
                "the result read back differs");
}

bool finiteFigure(const NoiseFigure& f) {
  return std::isfinite(f.value) && std::isfinite(f.lower) && !std::isnan(f.upper) && std::isfinite(f.tauFrom) &&
         std::isfinite(f.tauTo);
}

bool sameFigure(const NoiseFigure& a, const NoiseFigure& b) {
  return a.status == b.status && fuzz::same(a.value, b.value) && fuzz::same(a.lower, b.lower) &&
         fuzz::same(a.upper, b.upper) && a.tauFrom == b.tauFrom && a.tauTo == b.tauTo;
}

void checkNoiseFile(const std::string& in, const std::string& out) {
  io::NoiseFile noise;
  if (!fuzz::accepts(in, [&] { noise = io::readNoiseFile(in); })) return;
  for (const ChannelNoise& c : noise.report.channels) {
    fuzz::require(finiteFigure(c.white) && finiteFigure(c.instability) && finiteFigure(c.randomWalk) &&
                      std::isfinite(c.floorTau),
                  "a noise figure that is not finite");
    for (const AllanPoint& p : c.curve.points)
      fuzz::require(std::isfinite(p.tau) && std::isfinite(p.adev) && std::isfinite(p.lower) && !std::isnan(p.upper),
                    "an Allan point that is not finite");
  }
  io::writeFileAtomically(out, io::noiseReportJson(noise.report, noise.source).toStdString());
  io::NoiseFile back;
  fuzz::require(fuzz::accepts(out, [&] { back = io::readNoiseFile(out); }), "the noise written back is refused");
  bool same = back.report.samples == noise.report.samples && back.report.gaps == noise.report.gaps &&
              back.source.stillPeriod == noise.source.stillPeriod;
  for (std::size_t ch = 0; same && ch < 6; ++ch) {
    const ChannelNoise &a = back.report.channels[ch], &b = noise.report.channels[ch];
    same = sameFigure(a.white, b.white) && sameFigure(a.instability, b.instability) &&
           sameFigure(a.randomWalk, b.randomWalk) && a.floorTau == b.floorTau &&
           a.curve.points.size() == b.curve.points.size();
    for (std::size_t k = 0; same && k < b.curve.points.size(); ++k)
      same = a.curve.points[k].tau == b.curve.points[k].tau &&
             fuzz::same(a.curve.points[k].adev, b.curve.points[k].adev) &&
             fuzz::same(a.curve.points[k].upper, b.curve.points[k].upper);
  }
  fuzz::require(same, "the noise read back differs");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string in = fuzz::scratchPath("terms.json"), out = fuzz::scratchPath("terms-back.json");
  fuzz::writeInput(in, data, size);
  checkTermsFile(in, out);
  checkResultFile(in, out);
  checkNoiseFile(in, out);
  return 0;
}
