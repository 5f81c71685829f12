#include "workbench/guidance_panel.h"

#include <cmath>

#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QTimer>

#include "imucal/model/units.h"
#include "imucal/widgets/display_text.h"
#include "imucal/widgets/turn_animation.h"

namespace imucal::workbench {

namespace {

constexpr int kReplayPauseMs = 1000;  ///< pause before the turn's animation repeats
/// px: the cube, the step list and the instruction in large type beside each other.
constexpr int kMinimumWidth = 320;

/// A row of the step list per motion of a log's path: "3  92° about +x  → -z down".
QStringList pathTexts(const LogPath& path) {
  QStringList texts;
  for (std::size_t i = 0; i < path.motions.size(); ++i) {
    const LogMotion& m = path.motions[i];
    const long degrees = std::lround(m.angle / units::kDeg);
    const QString turn = m.aboutBodyAxis()
                             ? GuidancePanel::tr("%1  %2° about %3").arg(i + 1).arg(degrees).arg(
                                   widgets::axisText(m.nearestAxis, true))
                             : GuidancePanel::tr("%1  %2° about an oblique axis").arg(i + 1).arg(degrees);
    texts << (m.onFace ? GuidancePanel::tr("%1  → %2 down").arg(turn, widgets::axisText(m.downAfter, true))
                       : GuidancePanel::tr("%1  → on no face").arg(turn));
  }
  return texts;
}

/// A row of the step list per planned step: "3  +90° about +x  → -z down".
QStringList stepTexts(const Plan& plan) {
  QStringList texts;
  for (std::size_t i = 0; i < plan.steps.size(); ++i) {
    const PlannedStep& step = plan.steps[i];
    QString text = GuidancePanel::tr("%1  +%2° about %3  → %4 down")
                       .arg(i + 1)
                       .arg(std::lround(step.turn.angle / units::kDeg))
                       .arg(widgets::axisText(step.turn.axis, true), widgets::axisText(step.downAfter, true));
    if (step.replanned) text += QStringLiteral("  ") + GuidancePanel::tr("(re-planned)");
    texts << text;
  }
  return texts;
}

/// The step list's current row: the step under way (its turn, then its dwell), all done
/// from the final still period on.
int currentStepRow(const Guidance& g) {
  switch (g.state) {
    case SessionState::FinalStill:
    case SessionState::ExtraTurnsOffered:
    case SessionState::Finishing:
    case SessionState::Results: return g.stepCount;
    default: return g.step - 1;
  }
}

}  // namespace

GuidancePanel::GuidancePanel(QWidget* parent)
    : QWidget(parent),
      cube_(new widgets::CubeView),
      steps_(new widgets::StepList),
      instruction_(new QLabel),
      step_(new QLabel),
      progress_(new QProgressBar),
      offer_(new QWidget),
      accept_(new QPushButton(tr("Make the extra turns"))),
      decline_(new QPushButton(tr("Finish now"))) {
  auto* layout = new QGridLayout(this);
  auto* offerLayout = new QHBoxLayout(offer_);
  offerLayout->setContentsMargins(0, 0, 0, 0);
  offerLayout->addStretch(1);
  offerLayout->addWidget(accept_);
  offerLayout->addWidget(decline_);
  offerLayout->addStretch(1);
  accept_->setDefault(true);
  offer_->hide();
  connect(accept_, &QPushButton::clicked, this, &GuidancePanel::extraTurnsAccepted);
  connect(decline_, &QPushButton::clicked, this, &GuidancePanel::extraTurnsDeclined);
  QFont big = instruction_->font();
  big.setPointSizeF(big.pointSizeF() * 1.6);
  big.setBold(true);
  instruction_->setFont(big);
  instruction_->setAlignment(Qt::AlignCenter);
  instruction_->setWordWrap(true);
  step_->setAlignment(Qt::AlignCenter);
  progress_->setRange(0, 1000);
  progress_->setFormat(tr("%p % of the plan"));
  setMinimumWidth(kMinimumWidth);
  layout->addWidget(cube_, 0, 0);
  layout->addWidget(steps_, 0, 1);
  layout->addWidget(instruction_, 1, 0, 1, 2);
  layout->addWidget(offer_, 2, 0, 1, 2);
  layout->addWidget(step_, 3, 0, 1, 2);
  layout->addWidget(progress_, 4, 0, 1, 2);
  layout->setRowStretch(0, 1);
  layout->setColumnStretch(0, 3);
  layout->setColumnStretch(1, 2);
  connect(cube_, &widgets::CubeView::animationFinished, this, [this]() {
    if (shownTurn_ && !live_) QTimer::singleShot(kReplayPauseMs, this, &GuidancePanel::replayTurn);
  });
}

QString GuidancePanel::instruction() const { return instruction_->text(); }

QString GuidancePanel::stepText() const { return step_->text(); }

void GuidancePanel::show(const Session& session) {
  const Guidance& g = session.guidance();
  instruction_->setText(g.instruction);
  offer_->setVisible(g.cue == Guidance::Cue::ExtraTurns);
  QString stepText = g.stepCount > 0 ? tr("step %1 of %2 · %3").arg(g.step).arg(g.stepCount).arg(stateName(g.state))
                                     : stateName(g.state);
  if (g.stillRestarts > 0) stepText += QStringLiteral(" · ") + tr("still periods restarted: %1").arg(g.stillRestarts);
  step_->setText(stepText);
  progress_->setValue(static_cast<int>(g.progress * 1000.0 + 0.5));
  progress_->setFormat(session.logPath() ? tr("%p % of the log") : tr("%p % of the plan"));
  steps_->setSteps(session.logPath() ? pathTexts(*session.logPath())
                   : session.plan()  ? stepTexts(*session.plan())
                                     : QStringList());
  steps_->setCurrentStep(currentStepRow(g));

  running_ = session.isRunning();
  if (!running_ && live_) {
    live_ = false;
    cube_->setAttitude(session.attitude());  // the face it is on, no longer the measurement
  }
  // The turn under way, also while the face is checked: its end is the outline; its
  // progress shows where the tracker measures it about the turn's axis.
  targetTurn_ = session.currentTurn();
  targetAttitude_ = session.targetAttitude();
  turnMeasured_ = session.measured().turn().has_value();

  // The cube: the face the unit is on, and the turn due (previewed while it waits).
  const std::optional<Turn> turn = g.cue == Guidance::Cue::Rotate ? session.currentTurn() : std::nullopt;
  const bool attitudeChanged = !session.attitude().isApprox(shownAttitude_, 1e-12);
  if (attitudeChanged || g.step != shownStep_ || turn.has_value() != shownTurn_.has_value()) {
    shownAttitude_ = session.attitude();
    shownStep_ = g.step;
    shownTurn_ = turn;
    if (!live_) cube_->setAttitude(shownAttitude_);  // live: the next showLive() draws the unit
    if (turn) {
      cube_->showNextTurn(*turn);
      if (!live_) cube_->startAnimation();
    } else {
      cube_->clearNextTurn();
    }
  }
}

void GuidancePanel::showLive(const Quaternion& measured_nb, double turned, double rate) {
  if (!running_) return;
  live_ = true;
  std::optional<widgets::TurnProgress> progress;
  if (targetTurn_ && turnMeasured_) progress = widgets::TurnProgress{turned, targetTurn_->angle, rate, targetTurn_->rate};
  cube_->showLive(measured_nb, targetTurn_ ? targetAttitude_ : shownAttitude_, progress);
}

void GuidancePanel::replayTurn() {
  if (!shownTurn_ || live_) return;
  cube_->setAttitude(shownAttitude_);
  cube_->showNextTurn(*shownTurn_);
  cube_->startAnimation();
}

}  // namespace imucal::workbench
