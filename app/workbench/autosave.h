#pragma once
// Autosave: every `interval` a dirty document is written to a recovery file (the model file
// format, through io::WriteModelFile, so side files and atomic writes are the same as a save),
// with a note of the original path. A clean document (saved, or closed normally) removes its
// recovery file; after a crash the files stay and the next start offers to restore them.
#include <QDateTime>
#include <QObject>
#include <QTimer>
#include <QVector>

#include "app/workbench/document.h"

namespace flexdyn::workbench {

struct RecoveryFile {
  QString recovery_path;  ///< the autosaved model
  QString original_path;  ///< the document's file ("" = never saved)
  QDateTime saved_at;
};

class Autosaver : public QObject {
  Q_OBJECT
 public:
  /// `directory` "" = RecoveryDirectory().
  Autosaver(Document* document, int interval_ms, const QString& directory = QString(),
            QObject* parent = nullptr);
  ~Autosaver() override;  ///< a normal close: removes the recovery file
  /// Writes the recovery file now if the document is dirty. Returns false on a write error.
  bool autosaveNow();
  QString recoveryPath() const { return recovery_path_; }

  static QString RecoveryDirectory();
  /// Recovery files left by earlier sessions, newest first.
  static QVector<RecoveryFile> FindRecoveryFiles(const QString& directory = QString());
  static void Discard(const RecoveryFile& file);

 private:
  void removeRecoveryFile();
  Document* document_;
  QTimer timer_;
  QString directory_, recovery_path_;
};

}  // namespace flexdyn::workbench
