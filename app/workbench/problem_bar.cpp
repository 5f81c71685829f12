#include "workbench/problem_bar.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QToolButton>

namespace imucal::workbench {

ProblemBar::ProblemBar(QWidget* parent) : QFrame(parent), label_(new QLabel(this)), dismiss_(new QToolButton(this)) {
  setObjectName(QStringLiteral("problemBar"));
  setFrameShape(QFrame::StyledPanel);
  // Dark text on a pale amber: readable, and not colour alone (the text says what).
  setStyleSheet(QStringLiteral("#problemBar { background: #fff3cd; border: 1px solid #c9a227; }"));
  label_->setWordWrap(true);
  label_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  dismiss_->setText(tr("Dismiss"));
  dismiss_->setToolTip(tr("Hide this message"));
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(8, 4, 4, 4);
  layout->addWidget(label_, 1);
  layout->addWidget(dismiss_, 0, Qt::AlignTop);
  connect(dismiss_, &QToolButton::clicked, this, &ProblemBar::clear);
  hide();
}

void ProblemBar::showProblem(const QString& message) {
  label_->setText(message);
  show();
}

void ProblemBar::clear() {
  label_->clear();
  hide();
}

QString ProblemBar::message() const { return isHidden() ? QString() : label_->text(); }

}  // namespace imucal::workbench
