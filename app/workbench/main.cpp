// imucal-workbench: the guided calibration session in a window, or (--headless) the
// simulated default session writing its folder and report.
#include <QApplication>
#include <QSettings>
#include <QTimer>
#include <cstring>
#include <functional>
#include <memory>

#include "workbench/headless_run.h"
#include "workbench/language.h"
#include "workbench/main_window.h"

int main(int argc, char** argv) {
  // --help needs no window either: it is answered by the same parser, off screen, so
  // that it works without a display.
  bool headless = false;
  for (int i = 1; i < argc; ++i)
    for (const char* offScreen : {"--headless", "--help", "-h", "-?", "--help-all"})
      headless = headless || std::strcmp(argv[i], offScreen) == 0;
  QCoreApplication::setOrganizationName(QStringLiteral("imucal"));
  QCoreApplication::setApplicationName(QStringLiteral("imucal-workbench"));
  if (headless) {
    // No window, but the report draws the cube and the plots: a GUI application off screen.
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    imucal::workbench::installLanguage(QString());  // the system's
    return imucal::workbench::runHeadless(QCoreApplication::arguments());
  }
  QApplication app(argc, argv);
  QSettings settings;
  imucal::workbench::installLanguage(imucal::workbench::chosenLanguage(settings));
  std::unique_ptr<imucal::workbench::MainWindow> window;
  // A language chosen from the menu: a new window in it, shown before the old one closes
  // (closing the last window would end the application).
  std::function<void()> open = [&]() {
    auto next = std::make_unique<imucal::workbench::MainWindow>(settings);
    QObject::connect(next.get(), &imucal::workbench::MainWindow::languageChosen, next.get(), [&]() {
      QTimer::singleShot(0, [&]() {
        window->saveSettings();
        imucal::workbench::installLanguage(imucal::workbench::chosenLanguage(settings));
        auto old = std::move(window);
        open();
        old->close();
      });
    });
    next->show();
    window = std::move(next);
  };
  open();
  return QApplication::exec();
}
