#include "imucal/widgets/step_list.h"

#include <algorithm>


namespace imucal::widgets {

namespace {
// Narrow: the cube beside it matters more; a row that does not fit wraps.
constexpr int kHintWidth = 200;
constexpr int kMinimumWidth = 120;
}  // namespace

StepList::StepList(QWidget* parent) : QListWidget(parent) {
  setSelectionMode(QAbstractItemView::NoSelection);
  setFocusPolicy(Qt::NoFocus);
  setEditTriggers(QAbstractItemView::NoEditTriggers);
  // A narrow panel wraps a step's text rather than cutting it off.
  setWordWrap(true);
  setResizeMode(QListView::Adjust);
  setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
}

void StepList::setSteps(const QStringList& texts) {
  if (texts == texts_) return;
  texts_ = texts;
  current_ = std::min(current_, static_cast<int>(texts_.size()));
  clear();
  for (int i = 0; i < texts_.size(); ++i) addItem(new QListWidgetItem);
  restyle();
}

void StepList::setCurrentStep(int index) {
  index = std::clamp(index, -1, static_cast<int>(texts_.size()));
  if (index == current_) return;
  current_ = index;
  restyle();
}

StepList::State StepList::stateOf(int row) const {
  if (row < current_) return State::Done;
  if (row == current_) return State::Now;
  if (row == current_ + 1) return State::Next;
  return State::Later;
}

void StepList::restyle() {
  const QPalette& p = palette();
  for (int row = 0; row < count(); ++row) {
    QListWidgetItem* it = item(row);
    const State state = stateOf(row);
    // A marker before the text, so that the state reads without colour too.
    QString marker;
    switch (state) {
      case State::Done: marker = QStringLiteral("\u2713"); break;   // check mark
      case State::Now: marker = QStringLiteral("\u25B6"); break;    // right-pointing triangle
      case State::Next: marker = QStringLiteral("\u203A"); break;   // single right angle quote
      case State::Later: marker = QStringLiteral("\u2007"); break;  // figure space
    }
    it->setText(marker + QStringLiteral("  ") + texts_[row]);
    QFont font = this->font();
    font.setBold(state == State::Now);
    it->setFont(font);
    it->setBackground(state == State::Now ? p.brush(QPalette::Highlight) : QBrush());
    it->setForeground(state == State::Now    ? p.brush(QPalette::HighlightedText)
                      : state == State::Done ? p.brush(QPalette::Disabled, QPalette::Text)
                                             : p.brush(QPalette::Text));
  }
  scheduleDelayedItemsLayout();  // a row's height follows its font (wrapped in bold or not)
  if (current_ >= 0 && current_ < count()) scrollToItem(item(current_), QAbstractItemView::PositionAtCenter);
}

QSize StepList::sizeHint() const { return {kHintWidth, 300}; }
QSize StepList::minimumSizeHint() const { return {kMinimumWidth, 120}; }

}  // namespace imucal::widgets
