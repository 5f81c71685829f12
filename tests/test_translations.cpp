// The Simplified Chinese translation is complete: lupdate run over today's sources into
// a copy of translations/imucal_zh_CN.ts leaves no unfinished and no obsolete entry, and
// every translation keeps the placeholders (%1, %2, ...) of its source.
#include <QFile>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QXmlStreamReader>
#include <QtTest>
#include <set>

namespace {

const QString kTsFile = QStringLiteral(IMUCAL_SOURCE_DIR "/translations/imucal_zh_CN.ts");

struct Entry {
  QString context, source, translation, type;
};

std::vector<Entry> readTs(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) qFatal("cannot read %s", qPrintable(path));
  QXmlStreamReader xml(&file);
  std::vector<Entry> entries;
  QString context;
  while (!xml.atEnd()) {
    xml.readNext();
    if (!xml.isStartElement()) continue;
    if (xml.name() == QLatin1String("name")) context = xml.readElementText();
    if (xml.name() == QLatin1String("message")) entries.push_back({context, {}, {}, {}});
    if (xml.name() == QLatin1String("source")) entries.back().source = xml.readElementText();
    if (xml.name() == QLatin1String("translation")) {
      entries.back().type = xml.attributes().value(QLatin1String("type")).toString();
      entries.back().translation = xml.readElementText(QXmlStreamReader::IncludeChildElements);
    }
  }
  if (xml.hasError()) qFatal("%s: %s", qPrintable(path), qPrintable(xml.errorString()));
  return entries;
}

std::set<QString> placeholders(const QString& text) {
  std::set<QString> found;
  static const QRegularExpression pattern(QStringLiteral("%(\\d+|p)"));
  for (auto it = pattern.globalMatch(text); it.hasNext();) found.insert(it.next().captured(0));
  return found;
}

QString describe(const Entry& e) { return e.context + QStringLiteral(": ") + e.source; }

}  // namespace

class TestTranslations : public QObject {
  Q_OBJECT
 private slots:
  void upToDateWithTheSources() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString copy = dir.filePath(QStringLiteral("imucal_zh_CN.ts"));
    QVERIFY(QFile::copy(kTsFile, copy));
    QProcess lupdate;
    lupdate.setWorkingDirectory(QStringLiteral(IMUCAL_SOURCE_DIR));
    lupdate.start(QStringLiteral(IMUCAL_LUPDATE_PATH),
                  {QStringLiteral("-silent"), QStringLiteral("-no-obsolete"), QStringLiteral("-locations"),
                   QStringLiteral("none"), QStringLiteral("app"), QStringLiteral("widgets"), QStringLiteral("-ts"), copy});
    QVERIFY(lupdate.waitForFinished(60000));
    QCOMPARE(lupdate.exitCode(), 0);
    const std::vector<Entry> entries = readTs(copy);
    QVERIFY(entries.size() > 250);
    int unfinished = 0;
    for (const Entry& e : entries)
      if (e.type == QLatin1String("unfinished") || e.translation.isEmpty()) {
        qWarning("not translated: %s", qPrintable(describe(e)));
        ++unfinished;
      }
    QCOMPARE(unfinished, 0);
    // What lupdate found is what the committed file holds: nothing new, nothing gone.
    QCOMPARE(entries.size(), readTs(kTsFile).size());
  }

  void committedFileHasNoUnfinishedOrObsoleteEntry() {
    int bad = 0;
    for (const Entry& e : readTs(kTsFile))
      if (!e.type.isEmpty()) {  // "unfinished", "vanished" or "obsolete"
        qWarning("%s: %s", qPrintable(e.type), qPrintable(describe(e)));
        ++bad;
      }
    QCOMPARE(bad, 0);
  }

  void translationsKeepThePlaceholders() {
    for (const Entry& e : readTs(kTsFile))
      QVERIFY2(placeholders(e.source) == placeholders(e.translation), qPrintable(describe(e)));
  }
};

QTEST_APPLESS_MAIN(TestTranslations)
#include "test_translations.moc"
