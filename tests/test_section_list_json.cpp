// Section lists (mad-lab-fau/imucal's form): ranges with end excluded, and the errors
// for names and ranges that are not sections.
#include <QtTest>

#include "imucal/io/section_list_json.h"
#include "shared_data.h"
#include "test_support.h"

using namespace imucal;
using namespace imucal::io;
using namespace imucal::io::testing;

class TestSectionListJson : public QObject {
  Q_OBJECT
 private slots:
  void readsRangesWithEndExcluded() {
    FixtureFolder dir;
    const std::string path = dir.write(QStringLiteral("list.json"),
                                       R"({"x_p": {"start": 540, "end": 1271}, "z_a": {"start": 0, "end": 1},
                                           "y_rot": {"start": 8081, "end": 8405}})");
    const SixPositionSections s = readSectionList(path);
    QVERIFY(s.poses[0].has_value());
    QCOMPARE(s.poses[0]->first, std::size_t{540});
    QCOMPARE(s.poses[0]->last, std::size_t{1270});
    QCOMPARE(s.poses[5]->first, std::size_t{0});
    QCOMPARE(s.poses[5]->last, std::size_t{0});
    QVERIFY(!s.poses[1].has_value());
    QCOMPARE(s.turns[1]->last, std::size_t{8404});
    QVERIFY(!s.turns[0].has_value());
  }

  void realSessionListHasAllNineSections() {
    IMUCAL_REQUIRE_SHARED_DATA("imucal-ferraris-session");
    const SixPositionSections s =
        readSectionList(IMUCAL_SHARED_DATA_DIR "/imucal-ferraris-session/example_ferraris_session_list.json");
    for (const auto& pose : s.poses) QVERIFY(pose.has_value());
    for (const auto& turn : s.turns) QVERIFY(turn.has_value());
  }

  void badSections_data() {
    QTest::addColumn<QByteArray>("content");
    QTest::addColumn<int>("line");
    QTest::addColumn<QString>("field");
    QTest::addColumn<QString>("reason");
    QTest::newRow("unknown name") << QByteArray("{\"x_p\": {\"start\": 1, \"end\": 2},\n \"x_up\": {}}") << 2
                                  << "x_up" << "unknown section; known: x_p";
    QTest::newRow("end before start") << QByteArray("{\n\"y_a\": {\"start\": 10,\n \"end\": 10}}") << 3
                                      << "y_a.end" << "greater than start";
    QTest::newRow("fraction") << QByteArray("{\"z_rot\": {\"start\": 1.5, \"end\": 10}}") << 1 << "z_rot.start"
                              << "whole number";
    QTest::newRow("negative") << QByteArray("{\"z_rot\": {\"start\": -1, \"end\": 10}}") << 1 << "z_rot.start"
                              << "whole number >= 0";
    QTest::newRow("not a range") << QByteArray("{\"x_a\": [1, 2]}") << 1 << "x_a" << "must be an object";
    QTest::newRow("missing end") << QByteArray("{\"x_a\": {\"start\": 3}}") << 1 << "x_a.end" << "sample index";
  }

  void badSections() {
    QFETCH(QByteArray, content);
    QFETCH(int, line);
    QFETCH(QString, field);
    QFETCH(QString, reason);
    FixtureFolder dir;
    const std::string path = dir.write(QStringLiteral("bad.json"), content);
    IMUCAL_VERIFY_INPUT_ERROR(readSectionList(path), line, field, reason);
  }
};

QTEST_APPLESS_MAIN(TestSectionListJson)
#include "test_section_list_json.moc"
