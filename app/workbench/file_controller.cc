#include "app/workbench/file_controller.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QSettings>
#include <QWidget>

#include "core/io/model_file.h"

namespace flexdyn::workbench {
namespace {

constexpr int kMaxRecent = 10;
const char* const kFilter = "FlexDyn models (*.yaml *.yml);;All files (*)";

}  // namespace

FileController::FileController(Document* document, QWidget* window)
    : QObject(window), document_(document), window_(window) {}

QStringList FileController::recentFiles() const {
  return QSettings().value("recentFiles").toStringList();
}

void FileController::addRecent(const QString& path) {
  QStringList files = recentFiles();
  const QString absolute = QFileInfo(path).absoluteFilePath();
  files.removeAll(absolute);
  files.prepend(absolute);
  while (files.size() > kMaxRecent) files.removeLast();
  QSettings().setValue("recentFiles", files);
  emit recentFilesChanged();
}

bool FileController::maybeDiscard() {
  if (!document_->isDirty() || !window_->isVisible()) return true;
  const auto answer = QMessageBox::question(
      window_, "Unsaved changes",
      QString("%1 has unsaved changes. Save them?").arg(document_->displayName()),
      QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
  if (answer == QMessageBox::Save) return save();
  return answer == QMessageBox::Discard;
}

void FileController::newDocument() {
  if (!maybeDiscard()) return;
  document_->resetToNew();
}

bool FileController::open(const QString& path) {
  if (!maybeDiscard()) return false;
  open_diagnostics_ = Diagnostics{};
  if (!document_->load(path, &open_diagnostics_)) {
    emit message(QString("Cannot open %1: %2").arg(path, QString::fromStdString(open_diagnostics_.FormatAll())));
    return false;
  }
  addRecent(path);
  emit message(open_diagnostics_.has_errors()
                   ? QString("Opened %1 with %2 error(s)").arg(path).arg(open_diagnostics_.num_errors())
                   : QString("Opened %1").arg(path));
  return true;
}

void FileController::openDialog() {
  const QString path = QFileDialog::getOpenFileName(window_, "Open model", QString(), kFilter);
  if (!path.isEmpty()) open(path);
}

bool FileController::saveTo(const QString& path) {
  QString error;
  if (!document_->saveAs(path, &error)) {
    emit message("Save failed: " + error);
    if (window_->isVisible()) QMessageBox::warning(window_, "Save failed", error);
    return false;
  }
  addRecent(path);
  emit message(document_->hasErrors()
                   ? QString("Saved %1 (the model has errors: it cannot run until they are fixed)").arg(path)
                   : QString("Saved %1").arg(path));
  return true;
}

bool FileController::save() {
  if (document_->path().isEmpty()) return saveAs();
  return saveTo(document_->path());
}

bool FileController::saveAs() {
  QString path = QFileDialog::getSaveFileName(window_, "Save model as", document_->path(), kFilter);
  if (path.isEmpty()) return false;
  if (QFileInfo(path).suffix().isEmpty()) path += ".yaml";
  return saveTo(path);
}

void FileController::revert() {
  if (document_->path().isEmpty()) return;
  Diagnostics diagnostics;
  document_->load(document_->path(), &diagnostics);
  emit message("Reverted to " + document_->path());
}

bool FileController::exportYaml(const QString& path) {
  std::string error;
  if (!io::WriteModelFile(document_->spec(), path.toStdString(), &error, -1)) {
    emit message("Export failed: " + QString::fromStdString(error));
    return false;
  }
  emit message("Exported " + path);
  return true;
}

}  // namespace flexdyn::workbench
