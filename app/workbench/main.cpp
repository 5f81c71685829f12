// imucal-workbench: the guided calibration session in a window, or (--headless) the
// simulated default session writing its folder and report.
#include <QApplication>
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
    // No window, but the report draws the cube and the plots: a GUI application off screen.
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    return imucal::workbench::runHeadless(QCoreApplication::arguments());
  }
  QApplication app(argc, argv);
  QSettings settings;
  imucal::workbench::MainWindow window(settings);
  window.show();
  return QApplication::exec();
}
