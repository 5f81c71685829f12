#pragma once
// A test function whose worth is in many runs (a Monte Carlo over seeds, a planner
// against its dense reference) starts with IMUCAL_HEAVY_TEST(). It runs in every build;
// where the environment sets IMUCAL_SKIP_HEAVY (the sanitized builds of .ci/run, where
// it takes 15 to 20 times as long) it is skipped: its code paths run sanitized in the
// single-run tests, and a sanitizer finds nothing more in the twentieth seed.

#include <QTest>
#include <QtGlobal>

#define IMUCAL_HEAVY_TEST()                                        \
  do {                                                             \
    if (qEnvironmentVariableIsSet("IMUCAL_SKIP_HEAVY"))            \
      QSKIP("a heavy test, and IMUCAL_SKIP_HEAVY is set");         \
  } while (false)
