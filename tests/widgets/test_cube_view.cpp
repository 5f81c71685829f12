// The cube view: which face colour shows where at known attitudes (pixel checks through
// the projection the painter uses), the turn arrow and instruction, the animation, and
// live data: the target's outline, the turn's progress and the rate cue.
#include <algorithm>
#include <cmath>

#include <QImage>
#include <QPainter>
#include <QSignalSpy>
#include <QtTest>

#include "imucal/model/units.h"
#include "imucal/widgets/cube_painter.h"
#include "imucal/widgets/cube_projection.h"
#include "imucal/widgets/cube_view.h"
#include "imucal/widgets/turn_animation.h"

using namespace imucal;
using namespace imucal::widgets;

namespace {

const QSize kImageSize(400, 440);

QImage render(const CubeScene& scene) {
  QImage image(kImageSize, QImage::Format_ARGB32);
  image.fill(Qt::white);
  QPainter painter(&image);
  paintCube(painter, QRectF(image.rect()), scene);
  return image;
}

/// Faces only: no labels or arrows over the pixels the tests read.
CubeScene bareScene(const Quaternion& q_nb) {
  CubeScene scene;
  scene.attitude = q_nb;
  scene.faceLabels = false;
  scene.bodyAxes = false;
  return scene;
}

/// The pixel at a point of a face, half-way from its centre towards a corner.
QColor pixelOnFace(const QImage& image, const Quaternion& q_nb, const SignedAxis& face) {
  const Eigen::Vector3d p_b = face.vector() + 0.5 * Eigen::Vector3d::Unit((face.axis + 1) % 3) +
                              0.5 * Eigen::Vector3d::Unit((face.axis + 2) % 3);
  const QPointF p = CubeProjection(QRectF(image.rect())).toScreen(q_nb * p_b);
  return image.pixelColor(p.toPoint());
}

bool sameColour(const QColor& a, const QColor& b, int tolerance = 2) {
  return std::abs(a.red() - b.red()) <= tolerance && std::abs(a.green() - b.green()) <= tolerance &&
         std::abs(a.blue() - b.blue()) <= tolerance;
}

SignedAxis upAxis(const Quaternion& q_nb) {
  SignedAxis down = downAxis(q_nb);
  return {down.axis, -down.sign};
}

bool isBackground(const QColor& c) { return sameColour(c, Qt::white, 0); }

/// The twelve edges of the cube at q_nb on the screen, and whether a face the camera
/// sees has each.
std::vector<std::pair<QLineF, bool>> edgesOnScreen(const QImage& image, const Quaternion& q_nb) {
  const CubeProjection projection(QRectF(image.rect()));
  std::vector<std::pair<QLineF, bool>> edges;
  for (int axis = 0; axis < 3; ++axis)
    for (const double sa : {-1.0, 1.0})
      for (const double sb : {-1.0, 1.0}) {
        const Eigen::Vector3d along = Eigen::Vector3d::Unit(axis);
        const Eigen::Vector3d a = sa * Eigen::Vector3d::Unit((axis + 1) % 3);
        const Eigen::Vector3d b = sb * Eigen::Vector3d::Unit((axis + 2) % 3);
        const bool front =
            (q_nb * a).dot(projection.towardsCamera()) > 0.0 || (q_nb * b).dot(projection.towardsCamera()) > 0.0;
        edges.emplace_back(QLineF(projection.toScreen(q_nb * (a + b - along)), projection.toScreen(q_nb * (a + b + along))),
                           front);
      }
  return edges;
}

double distanceToSegment(const QPointF& p, const QLineF& line) {
  const QPointF d = line.p2() - line.p1();
  const double length2 = QPointF::dotProduct(d, d);
  const double s = std::clamp(QPointF::dotProduct(p - line.p1(), d) / length2, 0.0, 1.0);
  const QPointF foot = line.p1() + s * d;
  return std::hypot(p.x() - foot.x(), p.y() - foot.y());
}

/// Pixels of `rect` exactly of colour c (the inside of glyph strokes).
int pixelsOfColour(const QImage& image, const QRect& rect, const QColor& c) {
  int n = 0;
  for (int y = rect.top(); y <= rect.bottom(); ++y)
    for (int x = rect.left(); x <= rect.right(); ++x)
      if (sameColour(image.pixelColor(x, y), c, 0)) ++n;
  return n;
}

QByteArray describe(const QColor& actual, const QColor& expected) {
  return QStringLiteral("pixel %1, expected %2").arg(actual.name(), expected.name()).toUtf8();
}

}  // namespace

class TestCubeView : public QObject {
  Q_OBJECT

 private slots:
  void faceColoursAreDistinct() {
    const std::array<SignedAxis, 6> faces = {{{0, 1}, {0, -1}, {1, 1}, {1, -1}, {2, 1}, {2, -1}}};
    for (std::size_t i = 0; i < faces.size(); ++i)
      for (std::size_t j = i + 1; j < faces.size(); ++j)
        QVERIFY(!sameColour(faceBaseColour(faces[i]), faceBaseColour(faces[j]), 40));
  }

  void levelUnitShowsPlusZOnTop() {
    const Quaternion q = levelAttitude(0.0);
    const QColor top = pixelOnFace(render(bareScene(q)), q, {2, 1});
    QVERIFY2(sameColour(top, faceFill({2, 1}, q)), describe(top, faceFill({2, 1}, q)).constData());
  }

  void plusNinetyAboutXBringsPlusYOnTop() {
    // q_nb(after) = q_nb(before) * q(+x, 90 deg): body y, which pointed North-ish, is up.
    const Quaternion q = levelAttitude(0.0) * Quaternion(Eigen::AngleAxisd(90.0 * units::kDeg, Eigen::Vector3d::UnitX()));
    const QColor top = pixelOnFace(render(bareScene(q)), q, {1, 1});
    QVERIFY2(sameColour(top, faceFill({1, 1}, q)), describe(top, faceFill({1, 1}, q)).constData());
  }

  void minusXDownShowsPlusXOnTop() {
    for (const Quaternion& q : faceAttitudes(0.0)) {
      if (downAxis(q) != SignedAxis{0, -1}) continue;
      const QColor top = pixelOnFace(render(bareScene(q)), q, {0, 1});
      QVERIFY2(sameColour(top, faceFill({0, 1}, q)), describe(top, faceFill({0, 1}, q)).constData());
    }
  }

  void topFaceAtEveryFaceAttitude_data() {
    QTest::addColumn<int>("index");
    for (int i = 0; i < 24; ++i) QTest::newRow(QByteArray::number(i).constData()) << i;
  }
  void topFaceAtEveryFaceAttitude() {
    QFETCH(int, index);
    const Quaternion q = faceAttitudes(0.3)[index];
    const SignedAxis up = upAxis(q);
    const QColor top = pixelOnFace(render(bareScene(q)), q, up);
    QVERIFY2(sameColour(top, faceFill(up, q)), describe(top, faceFill(up, q)).constData());
    // and not any other face's colour at that attitude
    for (int axis = 0; axis < 3; ++axis)
      for (int sign : {1, -1})
        if (SignedAxis{axis, sign} != up) QVERIFY(!sameColour(top, faceFill({axis, sign}, q), 6));
  }

  void cameraSeesTheEastAndSouthSides() {
    // Level with body x East (heading 90 deg): +X faces East, -Y faces South.
    const Quaternion q = levelAttitude(90.0 * units::kDeg);
    const QImage image = render(bareScene(q));
    for (const SignedAxis face : {SignedAxis{0, 1}, SignedAxis{1, -1}}) {
      const QColor side = pixelOnFace(image, q, face);
      QVERIFY2(sameColour(side, faceFill(face, q)), describe(side, faceFill(face, q)).constData());
    }
    // The shading tells the three visible faces apart.
    QVERIFY(faceFill({2, 1}, q).lightness() > faceFill({0, 1}, q).lightness());
  }

  void arrowLabelsAndInstructionArePainted() {
    CubeScene scene;
    scene.attitude = levelAttitude(0.0);
    const QImage plain = render(scene);
    scene.nextTurn = TurnArrow{{1, 1}, 90.0 * units::kDeg};
    scene.instruction = QStringLiteral("rotate +90\u00B0 about +y");
    const QImage withTurn = render(scene);
    const QRectF band = CubeProjection(QRectF(plain.rect())).instructionRect();
    int changedInBand = 0, changedAbove = 0;
    for (int y = 0; y < plain.height(); ++y)
      for (int x = 0; x < plain.width(); ++x)
        if (plain.pixel(x, y) != withTurn.pixel(x, y)) ++(band.contains(x, y) ? changedInBand : changedAbove);
    QVERIFY2(changedInBand > 200, "the instruction was not written below the cube");
    QVERIFY2(changedAbove > 1000, "no turn arrow over the cube");
  }

  void outlineShowsTheTargetsEdgesWithoutFill() {
    // Half-way through +90 deg about +y: the cube at 45 deg, the target's edges apart.
    const Quaternion start = levelAttitude(0.3);
    const Quaternion measured = attitudeAfterTurn(start, {1, 1}, 45.0 * units::kDeg);
    const Quaternion target = attitudeAfterTurn(start, {1, 1}, 90.0 * units::kDeg);
    CubeScene scene = bareScene(measured);
    const QImage plain = render(scene);
    scene.outline = target;
    const QImage outlined = render(scene);

    const auto edges = edgesOnScreen(outlined, target);
    int front = 0;
    for (const auto& [edge, seen] : edges) {
      if (!seen) continue;
      ++front;
      const QColor c = outlined.pixelColor(edge.center().toPoint());
      QVERIFY2(c.lightness() < 60, describe(c, Qt::black).constData());
    }
    QCOMPARE(front, 9);  // three faces seen, nine edges
    // No fill: inside the target's faces, off all its edges (those behind show through),
    // the background stays where the solid cube does not cover it.
    const CubeProjection projection(QRectF(outlined.rect()));
    int backgroundInside = 0;
    for (int axis = 0; axis < 3; ++axis)
      for (const int sign : {1, -1}) {
        const SignedAxis face{axis, sign};
        if ((target * face.vector()).dot(projection.towardsCamera()) <= 0.0) continue;
        for (double u = -0.8; u <= 0.81; u += 0.1)
          for (double v = -0.8; v <= 0.81; v += 0.1) {
            const Eigen::Vector3d p_b = face.vector() + u * Eigen::Vector3d::Unit((axis + 1) % 3) +
                                        v * Eigen::Vector3d::Unit((axis + 2) % 3);
            const QPoint p = projection.toScreen(target * p_b).toPoint();
            const bool nearEdge = std::any_of(edges.begin(), edges.end(), [&](const auto& e) {
              return distanceToSegment(QPointF(p), e.first) < 8.0;
            });
            if (nearEdge || !isBackground(plain.pixelColor(p))) continue;
            ++backgroundInside;
            QVERIFY2(isBackground(outlined.pixelColor(p)), describe(outlined.pixelColor(p), Qt::white).constData());
          }
      }
    QVERIFY2(backgroundInside > 20, "no point of the target's faces outside the solid cube to check");
  }

  void progressAndRateTexts() {
    const TurnProgress progress{45.3 * units::kDeg, 90.0 * units::kDeg, 3.1 * units::kDeg, 3.0 * units::kDeg};
    QCOMPARE(progressText(progress), QStringLiteral("45 of 90\u00B0"));
    QCOMPARE(rateText(progress), QStringLiteral("3.1\u00B0/s \u2014 plan 3\u00B0/s \u00B7 about right"));
    TurnProgress slow = progress;
    slow.rate = 1.2 * units::kDeg;
    QCOMPARE(rateText(slow), QStringLiteral("1.2\u00B0/s \u2014 plan 3\u00B0/s \u00B7 too slow"));
  }

  void rateCueClassification_data() {
    QTest::addColumn<double>("rate");  // deg/s, against a plan of 3 deg/s
    QTest::addColumn<int>("cue");
    QTest::newRow("still") << 0.0 << int(RateCue::NotTurning);
    QTest::newRow("backwards") << -3.0 << int(RateCue::WrongWay);
    QTest::newRow("drifting back") << -0.59 << int(RateCue::NotTurning);
    QTest::newRow("creeping") << 0.59 << int(RateCue::NotTurning);
    QTest::newRow("slow") << 0.61 << int(RateCue::TooSlow);
    QTest::newRow("just slow") << 1.99 << int(RateCue::TooSlow);
    QTest::newRow("slow end of right") << 2.01 << int(RateCue::AboutRight);
    QTest::newRow("plan") << 3.0 << int(RateCue::AboutRight);
    QTest::newRow("plateau") << 3.1 << int(RateCue::AboutRight);
    QTest::newRow("fast end of right") << 4.49 << int(RateCue::AboutRight);
    QTest::newRow("fast") << 4.51 << int(RateCue::TooFast);
    QTest::newRow("flung") << 30.0 << int(RateCue::TooFast);
  }
  void rateCueClassification() {
    QFETCH(double, rate);
    QFETCH(int, cue);
    QCOMPARE(int(rateCue(rate * units::kDeg, 3.0 * units::kDeg)), cue);
  }

  void theRampsAtATurnsEndsAreNotJudged() {
    // A turn of 90 deg at 3 deg/s: 1 s ramps at both ends, 1.55 deg each. The simulated
    // unit's own slow-down there read "1.4 deg/s, too slow".
    TurnProgress p{89.5 * units::kDeg, 90.0 * units::kDeg, 1.4 * units::kDeg, 3.0 * units::kDeg};
    QCOMPARE(int(turnCue(p)), int(RateCue::Ramp));
    QVERIFY(!rateText(p).contains(QStringLiteral("too slow")));
    p.turned = 0.5 * units::kDeg;
    QCOMPARE(int(turnCue(p)), int(RateCue::Ramp));
    p.turned = 45.0 * units::kDeg;  // the plateau: judged
    QCOMPARE(int(turnCue(p)), int(RateCue::TooSlow));
  }

  void labelsHideNoOtherLabelOrArrow() {
    // At every attitude and every turn: the turn's angle is inside the picture and
    // off every axis letter ("90y"), and a face's name is clear of the arrow that leaves
    // its face ("+X" under the x arrow).
    const QRectF rect(QPointF(0.0, 0.0), QSizeF(kImageSize));
    const QFont font;
    double nearestShaft = 1e9;
    // Every face attitude, and each tilted by 6 deg about each axis either way (a unit set
    // down by hand, levelled from its gravity).
    std::vector<Quaternion> attitudes;
    for (const Quaternion& q : faceAttitudes(0.3)) {
      attitudes.push_back(q);
      for (int tilt = 0; tilt < 3; ++tilt)
        for (double angle : {-6.0, 6.0})
          attitudes.push_back(q * Quaternion(Eigen::AngleAxisd(angle * units::kDeg, Eigen::Vector3d::Unit(tilt))));
    }
    for (const Quaternion& q : attitudes)
      for (int axis = 0; axis < 3; ++axis)
        for (int sign : {1, -1}) {
          CubeScene scene;
          scene.attitude = q;
          scene.nextTurn = TurnArrow{{axis, sign}, 90.0 * units::kDeg};
          const CubeLayout layout = cubeLayout(rect, scene, font);
          QVERIFY(rect.contains(layout.turnAngle));
          // A letter's glyph fills the middle of its square.
          for (const QRectF& square : layout.axisLetters)
            QVERIFY2(!layout.turnAngle.intersects(square.adjusted(0.25 * square.width(), 0.25 * square.height(),
                                                                  -0.25 * square.width(), -0.25 * square.height())),
                     qPrintable(QStringLiteral("turn about %1").arg(QString::fromStdString(scene.nextTurn->axis.name()))));
          // The arrow that leaves a face, with its white halo, stays off the box of the
          // face's name.
          for (const auto& [face, box] : layout.faceLabels) {
            if (face.sign < 0) continue;
            nearestShaft = std::min(nearestShaft, segmentToPolygon(layout.axisShafts[std::size_t(face.axis)], box));
          }
        }
    const double scale = CubeProjection(rect).scale();
    qInfo("nearest arrow to its face's name: %.1f px (%.3f of the half edge)", nearestShaft, nearestShaft / scale);
    // The shaft's halo is 0.1 of the half edge wide (cube_painter.cpp).
    QVERIFY2(nearestShaft > 0.05 * scale, qPrintable(QString::number(nearestShaft / scale)));
  }

  void theOutlineShowsWhereAQuarterTurnEnds() {
    // A cube after a quarter turn has the silhouette it had: the outline of the turn's
    // end must differ from the outline of its start.
    CubeScene scene;
    scene.attitude = levelAttitude(0.0) * Quaternion(Eigen::AngleAxisd(30.0 * units::kDeg, Eigen::Vector3d::UnitY()));
    scene.outline = levelAttitude(0.0);
    const QImage atStart = render(scene);
    scene.outline = attitudeAfterTurn(levelAttitude(0.0), {1, 1}, 90.0 * units::kDeg);
    const QImage atEnd = render(scene);
    int differ = 0;
    for (int y = 0; y < atStart.height(); ++y)
      for (int x = 0; x < atStart.width(); ++x) differ += atStart.pixel(x, y) != atEnd.pixel(x, y) ? 1 : 0;
    QVERIFY2(differ > 500, qPrintable(QString::number(differ)));
  }

  void rateCueColoursAreDistinctAndPainted() {
    const std::array<RateCue, 5> cues = {RateCue::WrongWay, RateCue::NotTurning, RateCue::TooSlow,
                                         RateCue::AboutRight, RateCue::TooFast};
    for (std::size_t i = 0; i < cues.size(); ++i)
      for (std::size_t j = i + 1; j < cues.size(); ++j)
        QVERIFY(!sameColour(rateCueColour(cues[i]), rateCueColour(cues[j]), 40));

    // The progress is written below the cube, the rate line in its cue's colour.
    CubeScene scene = bareScene(levelAttitude(0.0));
    const QImage plain = render(scene);
    scene.progress = TurnProgress{45.0 * units::kDeg, 90.0 * units::kDeg, 3.0 * units::kDeg, 3.0 * units::kDeg};
    const QImage right = render(scene);
    scene.progress->rate = 6.0 * units::kDeg;
    const QImage fast = render(scene);
    const QRect band = CubeProjection(QRectF(plain.rect())).instructionRect().toAlignedRect() & plain.rect();
    const QColor green = rateCueColour(RateCue::AboutRight), red = rateCueColour(RateCue::TooFast);
    QCOMPARE(pixelsOfColour(plain, band, green), 0);
    QVERIFY(pixelsOfColour(right, band, green) > 10);
    QCOMPARE(pixelsOfColour(right, band, red), 0);
    QVERIFY(pixelsOfColour(fast, band, red) > 10);
    QCOMPARE(pixelsOfColour(fast, band, green), 0);
  }

  void liveDataReplacesTheAnimation() {
    CubeView view;
    view.resize(300, 330);
    view.setAnimationDuration(5000);
    const Quaternion start = levelAttitude(0.0);
    view.setAttitude(start);
    view.showNextTurn({0, 1}, 90.0 * units::kDeg);
    view.startAnimation();
    QVERIFY(view.isAnimating());
    QVERIFY(!view.isLive());

    const Quaternion measured = attitudeAfterTurn(start, {0, 1}, 30.0 * units::kDeg);
    const Quaternion target = attitudeAfterTurn(start, {0, 1}, 90.0 * units::kDeg);
    const TurnProgress progress{30.0 * units::kDeg, 90.0 * units::kDeg, 3.0 * units::kDeg, 3.0 * units::kDeg};
    view.showLive(measured, target, progress);
    QVERIFY(!view.isAnimating());
    QVERIFY(view.isLive());
    QVERIFY(angleBetween(view.attitude(), measured) < 1e-12);
    QVERIFY(angleBetween(*view.scene().outline, target) < 1e-12);
    QVERIFY(view.scene().progress.has_value());
    QVERIFY(view.scene().nextTurn.has_value());  // the arrow stays, about the measured axis
    QTest::qWait(50);
    QVERIFY(angleBetween(view.attitude(), measured) < 1e-12);  // no frame moved it

    view.startAnimation();  // a preview again: live data ends
    QVERIFY(!view.isLive());
    QVERIFY(!view.scene().progress.has_value());
    view.showLive(measured, target, std::nullopt);
    view.setAttitude(start);
    QVERIFY(!view.isLive());
  }

  void animationMathsHoldsTheAxisAndEndsExactly() {
    const Quaternion start = faceAttitudes(0.0)[5];
    const TurnAnimation animation(start, {1, -1}, 90.0 * units::kDeg, 2.0);
    QCOMPARE(animation.attitudeAt(-1.0).coeffs(), start.normalized().coeffs());
    const Quaternion expected = start * Quaternion(Eigen::AngleAxisd(-90.0 * units::kDeg, Eigen::Vector3d::UnitY()));
    QVERIFY(animation.attitudeAt(2.0).coeffs() == animation.target().coeffs());
    QVERIFY(angleBetween(animation.target(), expected) < 1e-12);
    // Half-way in time is half-way in angle (the profile is symmetric), about body -y.
    const Quaternion mid = animation.attitudeAt(1.0);
    const Eigen::Vector3d step_b = quaternionToRotationVector(start.conjugate() * mid);
    QVERIFY(std::abs(step_b.norm() - 45.0 * units::kDeg) < 1e-9);
    QVERIFY((step_b.normalized() - Eigen::Vector3d(0, -1, 0)).norm() < 1e-9);
  }

  void animationEndsExactlyAtTheTarget() {
    CubeView view;
    view.resize(300, 330);
    view.setAnimationDuration(150);
    const Quaternion start = faceAttitudes(0.0)[9];
    view.setAttitude(start);
    view.showNextTurn(Turn{{2, 1}, 90.0 * units::kDeg, 30.0 * units::kDeg, 0.0});
    QSignalSpy finished(&view, &CubeView::animationFinished);
    view.startAnimation();
    QVERIFY(view.isAnimating());
    QVERIFY(finished.wait(3000));
    const Quaternion expected = start * Quaternion(Eigen::AngleAxisd(90.0 * units::kDeg, Eigen::Vector3d::UnitZ()));
    QVERIFY((view.attitude().coeffs() - expected.coeffs()).cwiseAbs().maxCoeff() < 1e-12);
    QVERIFY(!view.isAnimating());
    QVERIFY(!view.scene().nextTurn.has_value());
  }

  void restartGoesBackToTheStartAndFinishesOnce() {
    CubeView view;
    view.setAnimationDuration(800);  // long enough that a slow machine restarts it mid-way
    const Quaternion start = levelAttitude(0.0);
    view.setAttitude(start);
    view.showNextTurn({0, -1}, 90.0 * units::kDeg);
    QSignalSpy finished(&view, &CubeView::animationFinished);
    view.startAnimation();
    QTest::qWait(120);
    QVERIFY(angleBetween(view.attitude(), start) > 1e-3);  // it moved
    view.startAnimation();                                 // restart
    QVERIFY(angleBetween(view.attitude(), start) < 1e-12);
    QVERIFY(view.scene().nextTurn.has_value());
    QVERIFY(finished.wait(3000));
    QTest::qWait(50);
    QCOMPARE(finished.count(), 1);
    const Quaternion expected = start * Quaternion(Eigen::AngleAxisd(-90.0 * units::kDeg, Eigen::Vector3d::UnitX()));
    QVERIFY(angleBetween(view.attitude(), expected) < 1e-12);
    // once more after the end: back to the start again
    view.startAnimation();
    QVERIFY(angleBetween(view.attitude(), start) < 1e-12);
    QVERIFY(finished.wait(3000));
    QCOMPARE(finished.count(), 2);
  }
};

QTEST_MAIN(TestCubeView)
#include "test_cube_view.moc"
