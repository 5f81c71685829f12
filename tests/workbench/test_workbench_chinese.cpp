// The workbench started in Simplified Chinese: the menus, tabs, actions and panels show
// the translation, and a picture of the planned window goes to screenshots/ for people
// to look at. Also: English shows the source texts, and the Language menu lists both.
#include <QAction>
#include <QDir>
#include <QGroupBox>
#include <QMenuBar>
#include <QSettings>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QtTest>

#include "workbench/language.h"
#include "workbench/main_window.h"

using namespace imucal::workbench;

namespace {

QStringList menuTitles(const MainWindow& window) {
  QStringList titles;
  for (QAction* menu : window.menuBar()->actions()) titles << menu->text();
  return titles;
}

QStringList tabTitles(const MainWindow& window) {
  QStringList titles;
  for (const QTabWidget* tabs : window.findChildren<QTabWidget*>())
    for (int i = 0; i < tabs->count(); ++i) titles << tabs->tabText(i);
  return titles;
}

QStringList groupTitles(const MainWindow& window) {
  QStringList titles;
  for (const QGroupBox* box : window.findChildren<QGroupBox*>()) titles << box->title();
  return titles;
}

}  // namespace

class TestWorkbenchChinese : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QVERIFY(QDir().mkpath(QStringLiteral(IMUCAL_SCREENSHOT_DIR))); }
  void cleanupTestCase() { installLanguage(QStringLiteral("en")); }

  void menusAndPanelsAreTranslated() {
    QCOMPARE(installLanguage(QStringLiteral("zh_CN")), QStringLiteral("zh_CN"));
    QTemporaryDir dir;
    QSettings settings(dir.filePath(QStringLiteral("settings.ini")), QSettings::IniFormat);
    MainWindow window(settings);
    window.resize(1600, 900);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QCOMPARE(window.windowTitle(), QStringLiteral("imucal 标定工作台"));
    QCOMPARE(menuTitles(window), QStringList({QStringLiteral("会话(&S)"), QStringLiteral("语言(&L)")}));
    QCOMPARE(window.action(MainWindow::Action::Plan)->text(), QStringLiteral("规划(&P)"));
    QCOMPARE(window.action(MainWindow::Action::Export)->text(), QStringLiteral("导出报告(&E)…"));
    const QStringList tabs = tabTitles(window);
    for (const char* title : {"规格", "计划", "数据源", "可观度", "估计值", "结果"})
      QVERIFY2(tabs.contains(QString::fromUtf8(title)), qPrintable(tabs.join(QLatin1Char(','))));
    const QStringList groups = groupTitles(window);
    for (const char* title : {"陀螺仪", "加速度计", "采样", "地点", "滤波器"})
      QVERIFY2(groups.contains(QString::fromUtf8(title)), qPrintable(groups.join(QLatin1Char(','))));
    window.action(MainWindow::Action::Plan)->trigger();
    QTest::qWait(200);
    QVERIFY(window.grab().toImage().save(QStringLiteral(IMUCAL_SCREENSHOT_DIR "/workbench-zh_CN-planned.png")));
  }

  void englishShowsTheSourceTexts() {
    QCOMPARE(installLanguage(QStringLiteral("en")), QStringLiteral("en"));
    QTemporaryDir dir;
    QSettings settings(dir.filePath(QStringLiteral("settings.ini")), QSettings::IniFormat);
    MainWindow window(settings);
    QCOMPARE(menuTitles(window), QStringList({QStringLiteral("&Session"), QStringLiteral("&Language")}));
    QStringList languages;
    for (const Language& language : availableLanguages()) languages << language.locale;
    QCOMPARE(languages, QStringList({QString(), QStringLiteral("en"), QStringLiteral("zh_CN")}));
  }
};

QTEST_MAIN(TestWorkbenchChinese)
#include "test_workbench_chinese.moc"
