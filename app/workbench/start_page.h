#pragma once
// The start page: a new empty model, the recent files, and the samples/ models with the first
// line of each file's header comment as description.
#include <QWidget>

class QListWidget;

namespace flexdyn::workbench {

class StartPage : public QWidget {
  Q_OBJECT
 public:
  StartPage(const QString& samples_dir, QWidget* parent = nullptr);
  void setRecentFiles(const QStringList& files);
  QListWidget* samplesList() const { return samples_; }

  /// The first header-comment line of a model file ("" if none).
  static QString Describe(const QString& path);

 signals:
  void openRequested(const QString& path);
  void newRequested();

 private:
  QListWidget* samples_;
  QListWidget* recent_;
};

}  // namespace flexdyn::workbench
