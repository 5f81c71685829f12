#pragma once
// What the window tests do as a user would.

#include <QLineEdit>
#include <QtTest>

#include "workbench/main_window.h"

namespace imucal::workbench {

/// Types `text` into the spec panel's field of `key` (its JSON key), editing finished.
inline void typeInto(MainWindow& window, const QString& key, const QString& text) {
  auto* edit = window.findChild<QLineEdit*>(key);
  QVERIFY2(edit, qPrintable(key));
  edit->setText(text);
  emit edit->editingFinished();
}

}  // namespace imucal::workbench
