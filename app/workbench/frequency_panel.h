#pragma once
// The Frequency response dock (issue 12 §4): Bode, Nichols and Nyquist plots of the checked
// transfer functions of the Transfer functions dock (or its current one), with the gain, phase
// and delay margins of the first as the loop L (1 + L = 0). Responses and margins are the core's
// (linear::CalcFrequencyResponseAuto, CalcMargins: what `flexdyn-cli freqresp` and `margins`
// print), computed on a worker; a newer request drops an older result. Export of each plot
// (PNG/SVG/PDF) and of the data (CSV).
#include <QFutureWatcher>
#include <QWidget>
#include <memory>
#include <optional>
#include <vector>

#include "core/linear/frequency_response.h"
#include "core/linear/margins.h"

class QLabel;
class QTabWidget;

namespace flexdyn::widgets {
class BodePlot;
class NicholsPlot;
class NyquistPlot;
}  // namespace flexdyn::widgets

namespace flexdyn::workbench {

class TransferFunctionPanel;

/// What the worker returns.
struct FrequencyResult {
  int generation = 0;
  std::vector<linear::FrequencyResponse> responses;
  std::vector<QString> labels;
  std::optional<linear::Margins> margins;  ///< of responses[0], if it could be computed
  /// Lightly damped poles of responses[0] inside its frequency range: (wn, what they belong to).
  std::vector<std::pair<double, std::string>> resonances;
  QString message;                          ///< why not (e.g. 1 + D = 0)
};

class FrequencyPanel : public QWidget {
  Q_OBJECT
 public:
  explicit FrequencyPanel(TransferFunctionPanel* transfer_functions, QWidget* parent = nullptr);

  /// Recomputes from the transfer-function panel (done on its changes).
  void refresh();
  bool isBusy() const { return busy_; }
  /// The last shown result (empty before the first).
  const FrequencyResult& result() const { return result_; }

  widgets::BodePlot* bode() const { return bode_; }
  widgets::NicholsPlot* nichols() const { return nichols_; }
  widgets::NyquistPlot* nyquist() const { return nyquist_; }
  QTabWidget* tabs() const { return tabs_; }

 signals:
  void updated();

 private:
  void onFinished();
  void exportCurrent();

  TransferFunctionPanel* transfer_functions_;
  QTabWidget* tabs_;
  widgets::BodePlot* bode_;
  widgets::NicholsPlot* nichols_;
  widgets::NyquistPlot* nyquist_;
  QLabel* status_;
  QFutureWatcher<FrequencyResult> watcher_;
  FrequencyResult result_;
  int generation_ = 0;
  bool busy_ = false;
  bool pending_ = false;
};

}  // namespace flexdyn::workbench
