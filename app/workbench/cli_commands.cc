#include "app/workbench/cli_commands.h"

#include <QFileInfo>
#include <QRegularExpression>
#include <QStringList>

namespace flexdyn::workbench {
namespace {

QString Quote(const QString& s) {
  if (!s.isEmpty() && s.indexOf(QRegularExpression("[^A-Za-z0-9_./=:+-]")) < 0) return s;
  QString q = s;
  q.replace("'", "'\\''");
  return "'" + q + "'";
}

QString Number(double v) { return QString::number(v, 'g', 17); }

}  // namespace

QString CliCommandLines(const ModelSpec& spec, const QString& model_path) {
  const QString model = Quote(model_path.isEmpty() ? QString("MODEL.yaml") : model_path);
  const QString stem = QFileInfo(model_path.isEmpty() ? QString("model") : model_path).completeBaseName();
  const SimulationSpec& sim = spec.simulation;
  QStringList lines;
  lines << "flexdyn-cli validate " + model;
  lines << QString("flexdyn-cli simulate %1 --t-end %2 --output-step %3 --rtol %4 --atol %5%6 --method %7 --out %8")
               .arg(model, Number(sim.t_end), Number(sim.output_step), Number(sim.rtol), Number(sim.atol),
                    sim.max_step > 0 ? " --max-step " + Number(sim.max_step) : QString(),
                    sim.method == IntegrationMethod::kBdf ? "bdf" : "adams", Quote(stem + ".csv"));
  lines << QString("flexdyn-plot %1 --out-dir %2").arg(Quote(stem + ".csv"), Quote(stem + "-plots"));
  lines << "flexdyn-cli eig " + model + " --equilibrium";
  return lines.join("\n") + "\n";
}

}  // namespace flexdyn::workbench
