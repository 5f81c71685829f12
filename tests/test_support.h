#pragma once
// Shared by the tests that read files: fixtures written on the fly, and a check of the
// InputError a reader throws.

#include <QByteArray>
#include <QFile>
#include <QString>
#include <QTemporaryDir>
#include <QTest>
#include <optional>
#include <string>

#include "imucal/io/input_error.h"

namespace imucal::io::testing {

/// Writes `content` to `path` (a fixture in a test's temporary folder); returns the path.
inline std::string writeFixture(const QString& path, const QByteArray& content) {
  QFile file(path);
  if (!file.open(QIODevice::WriteOnly) || file.write(content) != content.size())
    qFatal("cannot write the fixture %s", qPrintable(path));
  return path.toStdString();
}

/// A test's temporary folder of fixtures, removed with it.
class FixtureFolder {
 public:
  bool isValid() const { return dir_.isValid(); }
  /// The path of `name` in the folder.
  std::string path(const QString& name) const { return dir_.filePath(name).toStdString(); }
  /// Writes `content` to `name` in the folder; returns its path.
  std::string write(const QString& name, const QByteArray& content) const {
    return writeFixture(dir_.filePath(name), content);
  }

 private:
  QTemporaryDir dir_;
};

/// The InputError that `read` throws, or nothing when it returns.
template <typename Read>
std::optional<InputError> inputErrorOf(Read&& read) {
  try {
    read();
  } catch (const InputError& error) {
    return error;
  }
  return std::nullopt;
}

inline QString text(const QString& s) { return s; }
inline QString text(const char* s) { return QString::fromUtf8(s); }
inline QString text(const std::string& s) { return QString::fromStdString(s); }

}  // namespace imucal::io::testing

/// Checks that `read` (a statement) throws an InputError at `expectedLine`, for
/// `expectedField`, with a reason containing `reasonPart`. A macro, because QCOMPARE and
/// QVERIFY return from the test function.
#define IMUCAL_VERIFY_INPUT_ERROR(read, expectedLine, expectedField, reasonPart)         \
  do {                                                                                   \
    namespace t_ = imucal::io::testing;                                                  \
    const auto error_ = t_::inputErrorOf([&] { read; });                                 \
    QVERIFY2(error_.has_value(), "no InputError was thrown");                            \
    QVERIFY2(t_::text(error_->reason()).contains(t_::text(reasonPart)), error_->what()); \
    QCOMPARE(error_->line(), expectedLine);                                              \
    QCOMPARE(t_::text(error_->field()), t_::text(expectedField));                        \
  } while (false)
