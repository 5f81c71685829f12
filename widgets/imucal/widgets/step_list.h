#pragma once
// The plan's steps beside the cube, as QGroundControl lists a mission's items: the
// steps done ticked and grey, the one under way bold on the highlight colour, the next
// one marked. Two steps with the same text thus still read apart as the highlight moves
// down. Knows nothing of the session: the caller gives the texts and the current step.

#include <QListWidget>
#include <QStringList>

namespace imucal::widgets {

class StepList : public QListWidget {
  Q_OBJECT

 public:
  enum class State { Done, Now, Next, Later };

  explicit StepList(QWidget* parent = nullptr);

  /// One row per step, in order ("3  +90° about +x  → -z down"); keeps the current step.
  void setSteps(const QStringList& texts);
  QStringList steps() const { return texts_; }
  /// The step under way, 0-based: the rows before it are done, the one after is next.
  /// -1: none yet (row 0 is next); count(): all done.
  void setCurrentStep(int index);
  int currentStep() const { return current_; }

  /// What row `row` shows now.
  State stateOf(int row) const;

  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 private:
  void restyle();

  QStringList texts_;
  int current_ = -1;
};

}  // namespace imucal::widgets
