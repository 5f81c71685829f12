// imucal-workbench: the guided calibration session in a window, or (--headless, or no
// display) the simulated default session writing its folder.
#include <QApplication>
#include <QCoreApplication>
#include <QSettings>
#include <cstring>
#include <memory>

#include "workbench/headless_run.h"
#include "workbench/main_window.h"

int main(int argc, char** argv) {
  bool headless = false;
  for (int i = 1; i < argc; ++i) headless = headless || std::strcmp(argv[i], "--headless") == 0;
  QCoreApplication::setOrganizationName(QStringLiteral("imucal"));
  QCoreApplication::setApplicationName(QStringLiteral("imucal-workbench"));
  if (headless) {
    QCoreApplication app(argc, argv);
    return imucal::workbench::runHeadless(QCoreApplication::arguments());
  }
  QApplication app(argc, argv);
  QSettings settings;
  imucal::workbench::MainWindow window(settings);
  window.show();
  return QApplication::exec();
}
