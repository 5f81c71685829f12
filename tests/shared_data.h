#pragma once
// The real recordings the tests read live in ../shared/data beside the checkout
// (IMUCAL_SHARED_DATA_DIR), not in the repository (README, "Real recordings"). A test
// function that reads one starts with IMUCAL_REQUIRE_SHARED_DATA("folder"): without that
// folder it is skipped with a message naming it, which .ci/run and tools/quickstart.sh
// look for ("shared data missing"); with it, it runs.

#include <QDir>
#include <QFileInfo>
#include <QTest>

#define IMUCAL_REQUIRE_SHARED_DATA(folder)                                                                  \
  do {                                                                                                     \
    const QString imucalSharedFolder = QDir::cleanPath(QStringLiteral(IMUCAL_SHARED_DATA_DIR "/" folder)); \
    if (!QFileInfo(imucalSharedFolder).isDir())                                                            \
      QSKIP(qPrintable(QStringLiteral("shared data missing: ") + imucalSharedFolder));                     \
  } while (false)
