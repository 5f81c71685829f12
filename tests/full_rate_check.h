#pragma once
// The tests' check of issue 28's bound against the full-rate reference
// (full_rate_reference.h, which the benchmark shares without QtTest).

#include <QtTest>

#include "full_rate_reference.h"

namespace imucal::testing {

/// Prints d and verifies issue 28's bound: every estimate within 0.1 of its sigma and
/// every sigma within 0.1 %. A QVERIFY: call it last in a test function.
inline void verifyWithinFullRateBound(const FullRateDifference& d) {
  qInfo("estimates within %.4f sigma (%s), sigmas within %.4f %% (%s); %d passes, at full rate %d", d.estimate,
        d.estimateTerm.c_str(), 100.0 * d.sigma, d.sigmaTerm.c_str(), d.passes, d.referencePasses);
  QVERIFY(d.estimate < 0.1);
  QVERIFY(d.sigma < 1e-3);
}

}  // namespace imucal::testing
