#include "app/workbench/autosave.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSaveFile>
#include <QStandardPaths>
#include <QUuid>

#include "core/io/model_file.h"

namespace flexdyn::workbench {

QString Autosaver::RecoveryDirectory() {
  return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/recovery";
}

Autosaver::Autosaver(Document* document, int interval_ms, const QString& directory, QObject* parent)
    : QObject(parent), document_(document),
      directory_(directory.isEmpty() ? RecoveryDirectory() : directory) {
  recovery_path_ = directory_ + "/" + QUuid::createUuid().toString(QUuid::WithoutBraces) + ".yaml";
  connect(&timer_, &QTimer::timeout, this, &Autosaver::autosaveNow);
  connect(document, &Document::dirtyChanged, this, [this](bool dirty) {
    if (!dirty) removeRecoveryFile();
  });
  timer_.start(interval_ms);
}

Autosaver::~Autosaver() { removeRecoveryFile(); }

bool Autosaver::autosaveNow() {
  if (!document_->isDirty()) return true;
  QDir().mkpath(directory_);
  std::string error;
  if (!io::WriteModelFile(document_->spec(), recovery_path_.toStdString(), &error)) return false;
  QSaveFile note(recovery_path_ + ".origin");
  if (!note.open(QIODevice::WriteOnly)) return false;
  note.write(document_->path().toUtf8());
  return note.commit();
}

void Autosaver::removeRecoveryFile() {
  const QFileInfo info(recovery_path_);
  // The model, its note and any side files written next to it (<stem>.<body>.<field>.txt).
  for (const QFileInfo& f : QDir(directory_).entryInfoList({info.completeBaseName() + ".*"}, QDir::Files))
    QFile::remove(f.absoluteFilePath());
}

QVector<RecoveryFile> Autosaver::FindRecoveryFiles(const QString& directory) {
  const QDir dir(directory.isEmpty() ? RecoveryDirectory() : directory);
  QVector<RecoveryFile> files;
  for (const QFileInfo& f : dir.entryInfoList({"*.yaml"}, QDir::Files, QDir::Time)) {
    QFile note(f.absoluteFilePath() + ".origin");
    RecoveryFile r;
    r.recovery_path = f.absoluteFilePath();
    if (note.open(QIODevice::ReadOnly)) r.original_path = QString::fromUtf8(note.readAll());
    r.saved_at = f.lastModified();
    files.push_back(r);
  }
  return files;
}

void Autosaver::Discard(const RecoveryFile& file) {
  const QFileInfo info(file.recovery_path);
  for (const QFileInfo& f : info.dir().entryInfoList({info.completeBaseName() + ".*"}, QDir::Files))
    QFile::remove(f.absoluteFilePath());
}

}  // namespace flexdyn::workbench
