#pragma once
// What a plan must reach, per term (DESIGN.md sections 6 and 12): the spec's target
// observability degree (plan.target_observability, 0: none) and its target 1-sigma per
// group of terms (plan.target_sigma, in SI here; 0: none). A sigma target s_p is a degree
// too: sigma_p = prior_p / o_p (paper eq. 3), so sigma_p <= s_p exactly when
// o_p >= prior_p / s_p. Each term's required degree is the larger of the two; a term
// with neither, or with no prior (a term the spec leaves out), requires nothing.

#include "imucal/model/sensor_spec.h"

namespace imucal {

class PlanTarget {
 public:
  explicit PlanTarget(const SensorSpec& spec);

  /// The observability degree each term must reach; 0 where nothing is required.
  const TermVector& degree() const { return degree_; }
  /// The 1-sigma each term must reach (SI), prior / degree; 0 where nothing is required.
  TermVector sigma() const;
  /// The model's terms: 21, or 30 with g-sensitivity (beyond them nothing is required).
  int termCount() const { return termCount_; }
  /// Whether any term requires anything.
  bool any() const { return degree_.maxCoeff() > 0.0; }

  /// Every term at or above its required degree.
  bool met(const TermVector& observability) const;
  /// Whether term i is at or above its required degree.
  bool met(const TermVector& observability, int i) const;
  /// The capped progress of DESIGN.md section 6 in shares of each target:
  /// sum_p min(o_p / r_p, 1) over the terms that require r_p > 0. With one target degree
  /// for all terms this is eq. 2's sum_p min(o_p, sigma_max) divided by sigma_max, so the
  /// planner chooses the same turns; with targets in sigma, a term that needs degree 60
  /// counts as much as one that needs 5.
  double progress(const TermVector& observability) const;
  /// The smallest o_p / r_p over the terms that require something (1 or more: all met).
  double weakestShare(const TermVector& observability) const;

 private:
  TermVector prior_;
  TermVector degree_;
  int termCount_;
};

}  // namespace imucal
