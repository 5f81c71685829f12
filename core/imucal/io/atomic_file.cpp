#include "imucal/io/atomic_file.h"

#include <QSaveFile>
#include <QString>

#include "imucal/io/input_error.h"

namespace imucal::io {

void writeFileAtomically(const std::string& path, std::string_view bytes) {
  // QSaveFile writes to a temporary file beside `path` and renames it on commit();
  // destroyed without a commit, it removes the temporary file.
  QSaveFile file(QString::fromStdString(path));
  const auto fail = [&](const char* what) {
    throw InputError(path, 0, "", what + file.errorString().toStdString());
  };
  if (!file.open(QIODevice::WriteOnly)) fail("cannot open for writing: ");
  const auto size = static_cast<qint64>(bytes.size());
  if (file.write(bytes.data(), size) != size) fail("cannot write: ");
  if (!file.commit()) fail("cannot write: ");
}

}  // namespace imucal::io
