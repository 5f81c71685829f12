#include "workbench/findings_panel.h"

#include <QFrame>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QVBoxLayout>
#include <algorithm>

#include "imucal/widgets/display_text.h"

namespace imucal::workbench {

namespace {

/// The colour of a card's left edge and severity: the text says it too.
const char* severityColour(FilterEvent::Severity severity) {
  switch (severity) {
    case FilterEvent::Severity::Info: return "#7a7a7a";
    case FilterEvent::Severity::Warning: return "#b36b00";
    case FilterEvent::Severity::Error: break;
  }
  return "#b00000";
}

QString originText(Finding::Origin origin) {
  switch (origin) {
    case Finding::Origin::Log: return FindingsPanel::tr("log");
    case Finding::Origin::LiveFilter: return FindingsPanel::tr("live filter");
    case Finding::Origin::Calibration: break;
  }
  return FindingsPanel::tr("calibration");
}

}  // namespace

FindingsPanel::FindingsPanel(QWidget* parent) : QWidget(parent), summary_(new QLabel) {
  summary_->setWordWrap(true);
  auto* content = new QWidget;
  cards_ = new QVBoxLayout(content);
  cards_->setContentsMargins(0, 0, 0, 0);
  cards_->setSpacing(4);
  cards_->addStretch(1);
  // The cards wrap their text to the pane's width: no horizontal scroll.
  auto* area = new QScrollArea;
  area->setWidget(content);
  area->setWidgetResizable(true);
  area->setFrameShape(QFrame::NoFrame);
  area->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(summary_);
  layout->addWidget(area, 1);
  summary_->setText(summary());
}

QWidget* FindingsPanel::makeCard(const Finding& finding) {
  auto* card = new QFrame;
  card->setObjectName(QStringLiteral("finding"));
  card->setStyleSheet(QStringLiteral("#finding { border: 1px solid #d0d0d0; border-left: 4px solid %1; "
                                     "background: palette(base); }")
                          .arg(QLatin1String(severityColour(finding.severity))));
  auto* layout = new QVBoxLayout(card);
  layout->setContentsMargins(8, 4, 8, 4);
  layout->setSpacing(2);
  const QString when = finding.timed ? tr("t = %1 s").arg(widgets::fixedText(finding.t, 1)) : tr("whole run");
  auto* heading = new QLabel(tr("%1 · %2 · %3").arg(severityText(finding.severity), when, originText(finding.origin)));
  heading->setStyleSheet(QStringLiteral("color: %1; font-weight: bold;").arg(QLatin1String(severityColour(finding.severity))));
  auto* text = new QLabel(finding.text);
  text->setWordWrap(true);
  text->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(heading);
  layout->addWidget(text);
  if (finding.action) {
    auto* row = new QHBoxLayout;
    auto* todo = new QLabel(tr("What to do: %1").arg(finding.action->text));
    todo->setWordWrap(true);
    auto* button = new QPushButton(tr("Calibrate again with this change"));
    button->setEnabled(actionsEnabled_);
    const std::vector<SpecChange> changes = finding.action->changes;
    connect(button, &QPushButton::clicked, this, [this, changes]() { emit changeRequested(changes); });
    buttons_.push_back(button);
    row->addWidget(todo, 1);
    row->addWidget(button, 0, Qt::AlignTop);
    layout->addLayout(row);
  }
  return card;
}

void FindingsPanel::setFindings(std::vector<Finding> findings) {
  // The live filter's list only grows: the cards stay while it is the same.
  const auto same = [](const Finding& a, const Finding& b) {
    return a.t == b.t && a.severity == b.severity && a.origin == b.origin && a.text == b.text &&
           a.action.has_value() == b.action.has_value();
  };
  if (findings.size() == findings_.size() && std::equal(findings.begin(), findings.end(), findings_.begin(), same) &&
      cards_->count() == static_cast<int>(findings_.size()) + 1)
    return;
  findings_ = std::move(findings);
  buttons_.clear();
  while (cards_->count() > 1) {  // the stretch stays last
    QLayoutItem* item = cards_->takeAt(0);
    delete item->widget();
    delete item;
  }
  for (std::size_t i = 0; i < findings_.size(); ++i) cards_->insertWidget(static_cast<int>(i), makeCard(findings_[i]));
  summary_->setText(summary());
}

QString FindingsPanel::summary() const {
  if (findings_.empty()) return tr("No findings.");
  int warnings = 0, errors = 0, notes = 0, actions = 0;
  for (const Finding& f : findings_) {
    warnings += f.severity == FilterEvent::Severity::Warning ? 1 : 0;
    errors += f.severity == FilterEvent::Severity::Error ? 1 : 0;
    notes += f.severity == FilterEvent::Severity::Info ? 1 : 0;
    actions += f.action ? 1 : 0;
  }
  QString text = tr("%1, %2, %3")
                     .arg(widgets::countText(errors, tr("%1 error"), tr("%1 errors")),
                          widgets::countText(warnings, tr("%1 warning"), tr("%1 warnings")),
                          widgets::countText(notes, tr("%1 note"), tr("%1 notes")));
  if (actions > 0) text = tr("%1; %2 with a change to try").arg(text).arg(actions);
  return text;
}

QString FindingsPanel::tabTitle() const {
  int count = 0;
  for (const Finding& f : findings_) count += f.severity != FilterEvent::Severity::Info ? 1 : 0;
  return count > 0 ? tr("Findings (%1)").arg(count) : tr("Findings");
}

void FindingsPanel::setActionsEnabled(bool enabled) {
  actionsEnabled_ = enabled;
  for (QPushButton* button : buttons_) button->setEnabled(enabled);
}

}  // namespace imucal::workbench
