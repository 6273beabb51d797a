#pragma once
// The workbench's headless mode (`flexdyn MODEL --headless DIR`): opens the model, runs it,
// linearizes it at the initial state, sets up a transfer function, and then saves a screenshot
// of every panel and the figures of every plot (PDF, SVG, PNG) into DIR — what CI and a report
// script use to get the GUI's pictures without a person at the screen. Each step waits for the
// workers by polling, never by blocking the GUI thread.
#include <QObject>
#include <QString>
#include <QStringList>
#include <QTimer>
#include <functional>

namespace flexdyn::workbench {

class MainWindow;

struct HeadlessOptions {
  QString output_dir;
  bool run = true;
  double t_end_s = -1.0;  ///< < 0: the model's
  /// Transfer function "TYPE:INPUT:OUTPUT" (TYPE channel or I..VII; names or 1-based indices);
  /// empty: a typed III 1:1 for models with controllers, else channel 1:1.
  QString transfer_function;
};

class HeadlessTour : public QObject {
  Q_OBJECT
 public:
  HeadlessTour(MainWindow* window, const HeadlessOptions& options, QObject* parent = nullptr);
  void start();
  /// Files written so far.
  const QStringList& written() const { return written_; }

 signals:
  /// The tour ended; `ok` false if a step failed (*message says which).
  void finished(bool ok, const QString& message);

 private:
  using Step = std::function<bool()>;  // returns true when done (polled until then)
  void addStep(const QString& name, Step step);
  void next();
  void fail(const QString& message);
  bool grab(QWidget* widget, const QString& name);
  bool exportFigures();

  MainWindow* window_;
  HeadlessOptions options_;
  QList<QPair<QString, Step>> steps_;
  int current_ = 0;
  QTimer poll_;
  int waited_ms_ = 0;
  QStringList written_;
  QStringList problems_;
};

}  // namespace flexdyn::workbench
