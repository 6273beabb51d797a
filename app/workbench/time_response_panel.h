#pragma once
// The Time response dock (issue 12 §6): the linear model's response to a step, impulse, sine or
// tabulated input on one input, or its free response from a mode's shape (an initial condition) (CR-144020 III-75: exact discretization, or the report's Adams method III-76), as
// `flexdyn-cli lsim` computes it, with the chosen outputs plotted and, for comparison, the same
// channel of a nonlinear run as its deviation from the run's first row.
#include <QFutureWatcher>
#include <QWidget>
#include <optional>

#include "app/workbench/linear_analysis.h"
#include "app/workbench/run_manager.h"
#include "core/linear/time_response.h"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QwtPlotCurve;

namespace flexdyn::widgets {
class TimeHistoryPlot;
}  // namespace flexdyn::widgets

namespace flexdyn::workbench {

class TimeResponsePanel : public QWidget {
  Q_OBJECT
 public:
  TimeResponsePanel(LinearAnalysis* analysis, RunManager* runs, QWidget* parent = nullptr);

  struct Setup {
    QString input;  ///< name or 1-based index
    linear::InputSignal::Kind kind = linear::InputSignal::Kind::kStep;
    double amplitude = 1.0;
    double frequency_rad_s = 1.0;
    double t_final_s = 10.0;
    double dt_s = 0.01;
    linear::TimeResponseOptions::Method method = linear::TimeResponseOptions::Method::kExact;
    /// kTable: a file of columns t, u (s, input unit), as `flexdyn-cli lsim --input-signal FILE`.
    QString table_file;
    /// >= 0: no input; the free response from x0 = amplitude Re(v) of this mode (0-based index
    /// into the linear model's modes), i.e. Re(amplitude v e^(lambda t)).
    int initial_mode = -1;
  };
  /// Computes the response on a worker; false (reason shown) if the setup is invalid.
  bool compute(const Setup& setup);
  bool isBusy() const { return busy_; }
  /// The last response (with the names of its inputs and outputs), if any.
  const std::optional<linear::TimeResponse>& response() const { return response_; }
  /// Plots these outputs (names) of the response.
  void setShownOutputs(const QStringList& names);
  /// Overlays column `column` of run `run_id` as its deviation from the run's first row.
  bool setRunOverlay(int run_id, const QString& column);
  /// Writes the response like `flexdyn-cli lsim`: t_s, the inputs, the outputs.
  bool exportCsv(const QString& path, QString* error) const;

  widgets::TimeHistoryPlot* plot() const { return plot_; }
  QLabel* statusLabel() const { return status_; }

 signals:
  void computed();

 private:
  void refillChannels();
  void replot();

  LinearAnalysis* analysis_;
  RunManager* runs_;
  QComboBox* input_;
  QComboBox* kind_;
  QDoubleSpinBox *amplitude_, *frequency_, *t_final_, *dt_;
  QComboBox* method_;
  QLineEdit* table_file_;
  QDoubleSpinBox* mode_;
  QLineEdit* output_filter_;
  QListWidget* outputs_;
  QComboBox* run_;
  QComboBox* run_column_;
  widgets::TimeHistoryPlot* plot_;
  QLabel* status_;
  QwtPlotCurve* overlay_ = nullptr;
  QFutureWatcher<linear::TimeResponse> watcher_;
  std::optional<linear::TimeResponse> response_;
  std::vector<std::string> input_names_, output_names_;
  bool busy_ = false;
};

}  // namespace flexdyn::workbench
