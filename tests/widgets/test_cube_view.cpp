// The cube view: which face colour shows where at known attitudes (pixel checks through
// the projection the painter uses), the turn arrow and instruction, and the animation.
#include <QImage>
#include <QPainter>
#include <QSignalSpy>
#include <QtTest>

#include "imucal/model/units.h"
#include "imucal/widgets/cube_painter.h"
#include "imucal/widgets/cube_projection.h"
#include "imucal/widgets/cube_view.h"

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
