#include "workbench/language.h"

#include <QCoreApplication>
#include <QDir>
#include <QLocale>
#include <QTranslator>
#include <memory>

// Q_INIT_RESOURCE may not stand inside a namespace; it keeps the resource of the static
// imucal_translations library from being dropped by the linker.
static void initTranslationResources() { Q_INIT_RESOURCE(translations); }

namespace imucal::workbench {

namespace {

const QString kSettingsKey = QStringLiteral("language");
const QString kEnglish = QStringLiteral("en");

/// "imucal_zh_CN.qm" -> "zh_CN".
QString localeOfFile(const QString& fileName) {
  return fileName.mid(7, fileName.size() - 7 - 3);
}

std::unique_ptr<QTranslator>& installed() {
  static std::unique_ptr<QTranslator> translator;
  return translator;
}

}  // namespace

std::vector<Language> availableLanguages() {
  initTranslationResources();
  std::vector<Language> languages = {
      {QString(), QCoreApplication::translate("imucal::workbench::Language", "System language")},
      {kEnglish, QStringLiteral("English")}};
  const QDir folder(QStringLiteral(":/translations"));
  for (const QString& file : folder.entryList({QStringLiteral("imucal_*.qm")}, QDir::Files, QDir::Name)) {
    const QString locale = localeOfFile(file);
    languages.push_back({locale, QLocale(locale).nativeLanguageName()});
  }
  return languages;
}

QString chosenLanguage(const QSettings& settings) { return settings.value(kSettingsKey).toString(); }

void chooseLanguage(QSettings& settings, const QString& locale) {
  if (locale.isEmpty())
    settings.remove(kSettingsKey);
  else
    settings.setValue(kSettingsKey, locale);
}

QString installLanguage(const QString& locale) {
  initTranslationResources();
  if (installed()) QCoreApplication::removeTranslator(installed().get());
  installed().reset();
  const QLocale wanted = locale.isEmpty() ? QLocale::system() : QLocale(locale);
  auto translator = std::make_unique<QTranslator>();
  // QTranslator::load with a QLocale tries zh_CN, then zh, and so on, for each UI language.
  if (locale != kEnglish &&
      translator->load(wanted, QStringLiteral("imucal"), QStringLiteral("_"), QStringLiteral(":/translations"))) {
    QCoreApplication::installTranslator(translator.get());
    installed() = std::move(translator);
    return wanted.name();
  }
  return kEnglish;
}

}  // namespace imucal::workbench
