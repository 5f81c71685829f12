#pragma once
// The workbench's language (DESIGN.md section 10): English is the source, other languages
// come from the .qm files embedded under :/translations (translations/). It follows the
// system locale unless the user chose one in the Language menu (kept in the settings).

#include <QSettings>
#include <QString>
#include <vector>

namespace imucal::workbench {

/// A language the workbench can show: its locale name ("zh_CN"; "" for the system's)
/// and its name as its speakers write it.
struct Language {
  QString locale;
  QString nativeName;
};

/// "Follow the system" first, then English, then every embedded translation.
std::vector<Language> availableLanguages();

/// The locale the settings ask for ("" = the system's).
QString chosenLanguage(const QSettings& settings);
void chooseLanguage(QSettings& settings, const QString& locale);

/// Installs the translation for `locale` ("" = the system locale) into the application,
/// replacing the one installed before; English needs none. Returns the locale shown.
QString installLanguage(const QString& locale);

}  // namespace imucal::workbench
