#include "workbench/guidance_panel.h"

#include <QLabel>
#include <QProgressBar>
#include <QTimer>
#include <QVBoxLayout>

namespace imucal::workbench {

namespace {
constexpr int kReplayPauseMs = 1000;  ///< pause before the turn's animation repeats
}

GuidancePanel::GuidancePanel(QWidget* parent)
    : QWidget(parent),
      cube_(new widgets::CubeView),
      instruction_(new QLabel),
      step_(new QLabel),
      progress_(new QProgressBar) {
  auto* layout = new QVBoxLayout(this);
  QFont big = instruction_->font();
  big.setPointSizeF(big.pointSizeF() * 1.6);
  big.setBold(true);
  instruction_->setFont(big);
  instruction_->setAlignment(Qt::AlignCenter);
  instruction_->setWordWrap(true);
  step_->setAlignment(Qt::AlignCenter);
  progress_->setRange(0, 1000);
  progress_->setFormat(tr("%p % of the plan"));
  setMinimumWidth(360);
  layout->addWidget(cube_, 1);
  layout->addWidget(instruction_);
  layout->addWidget(step_);
  layout->addWidget(progress_);
  connect(cube_, &widgets::CubeView::animationFinished, this, [this]() {
    if (shownTurn_) QTimer::singleShot(kReplayPauseMs, this, &GuidancePanel::replayTurn);
  });
}

QString GuidancePanel::instruction() const { return instruction_->text(); }

void GuidancePanel::show(const Session& session) {
  const Guidance& g = session.guidance();
  instruction_->setText(g.instruction);
  QString stepText = g.stepCount > 0 ? tr("step %1 of %2 · %3").arg(g.step).arg(g.stepCount).arg(stateName(g.state))
                                     : stateName(g.state);
  if (g.stillRestarts > 0) stepText += QStringLiteral(" · ") + tr("still periods restarted: %1").arg(g.stillRestarts);
  step_->setText(stepText);
  progress_->setValue(static_cast<int>(g.progress * 1000.0 + 0.5));

  // The cube: the face the unit is on, and the turn due (animated while it waits).
  const std::optional<Turn> turn = g.cue == Guidance::Cue::Rotate ? session.currentTurn() : std::nullopt;
  const bool attitudeChanged = !session.attitude().isApprox(shownAttitude_, 1e-12);
  if (attitudeChanged || g.step != shownStep_ || turn.has_value() != shownTurn_.has_value()) {
    shownAttitude_ = session.attitude();
    shownStep_ = g.step;
    shownTurn_ = turn;
    cube_->setAttitude(shownAttitude_);
    if (turn) {
      cube_->showNextTurn(*turn);
      cube_->startAnimation();
    } else {
      cube_->clearNextTurn();
    }
  }
}

void GuidancePanel::replayTurn() {
  if (!shownTurn_) return;
  cube_->setAttitude(shownAttitude_);
  cube_->showNextTurn(*shownTurn_);
  cube_->startAnimation();
}

}  // namespace imucal::workbench
