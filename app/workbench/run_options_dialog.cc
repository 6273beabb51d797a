#include "app/workbench/run_options_dialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>
#include <cmath>

#include "core/io/units.h"

namespace flexdyn::workbench {
namespace {

QString Number(double value) { return QString::number(value, 'g', 12); }

// A number as the model file would read it (units allowed: "10 min", "5 ms"), or NaN.
double ParseValue(const QLineEdit* edit, const io::Dimension& dimension) {
  double value = 0.0;
  std::string error, hint;
  return io::ParseQuantity(edit->text().trimmed().toStdString(), dimension, &value, &error, &hint)
             ? value
             : std::nan("");
}

}  // namespace

RunOptionsDialog::RunOptionsDialog(const RunOptions& options, const SimulationSpec& model_defaults,
                                   QWidget* parent)
    : QDialog(parent), model_defaults_(model_defaults) {
  setWindowTitle(tr("Run options"));
  auto* form = new QFormLayout;
  t_end_ = new QLineEdit;
  output_step_ = new QLineEdit;
  rtol_ = new QLineEdit;
  atol_ = new QLineEdit;
  max_step_ = new QLineEdit;
  method_ = new QComboBox;
  method_->addItem(tr("Adams (non-stiff)"), static_cast<int>(IntegrationMethod::kAdams));
  method_->addItem(tr("BDF (stiff flexible models)"), static_cast<int>(IntegrationMethod::kBdf));
  conventional_ = new QCheckBox(tr("Conventional formulation (no geometric stiffening)"));
  form->addRow(tr("End time t_end [s]"), t_end_);
  form->addRow(tr("Output step [s]"), output_step_);
  form->addRow(tr("Relative tolerance"), rtol_);
  form->addRow(tr("Absolute tolerance"), atol_);
  form->addRow(tr("Maximum step [s] (0 = none)"), max_step_);
  form->addRow(tr("Method"), method_);
  form->addRow(QString(), conventional_);
  problems_ = new QLabel;
  problems_->setObjectName(QStringLiteral("runOptionsProblems"));
  problems_->setStyleSheet(QStringLiteral("color: #b00020"));
  problems_->setWordWrap(true);

  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
  QPushButton* defaults = buttons->addButton(tr("Model defaults"), QDialogButtonBox::ResetRole);
  connect(defaults, &QPushButton::clicked, this,
          [this]() { setOptions(RunOptions::FromSpec(model_defaults_)); });
  connect(buttons, &QDialogButtonBox::accepted, this, [this]() {
    if (problems().isEmpty()) accept();
  });
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  for (QLineEdit* edit : {t_end_, output_step_, rtol_, atol_, max_step_})
    connect(edit, &QLineEdit::textChanged, this, &RunOptionsDialog::updateProblems);

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(problems_);
  layout->addWidget(buttons);
  setOptions(options);
}

void RunOptionsDialog::setOptions(const RunOptions& options) {
  const integration::SimulationOptions& s = options.simulation;
  t_end_->setText(Number(s.t_end));
  output_step_->setText(Number(s.output_step));
  rtol_->setText(Number(s.rtol));
  atol_->setText(Number(s.atol));
  max_step_->setText(Number(s.max_step));
  method_->setCurrentIndex(method_->findData(static_cast<int>(s.method)));
  conventional_->setChecked(options.conventional);
  updateProblems();
}

RunOptions RunOptionsDialog::options() const {
  RunOptions options;
  integration::SimulationOptions& s = options.simulation;
  s.t_end = ParseValue(t_end_, io::kTime);
  s.output_step = ParseValue(output_step_, io::kTime);
  s.rtol = ParseValue(rtol_, io::kDimensionless);
  s.atol = ParseValue(atol_, io::kDimensionless);
  s.max_step = ParseValue(max_step_, io::kTime);
  s.method = static_cast<IntegrationMethod>(method_->currentData().toInt());
  options.conventional = conventional_->isChecked();
  return options;
}

QString RunOptionsDialog::problems() const {
  return QString::fromStdString(integration::CheckSimulationOptions(options().simulation)).trimmed();
}

void RunOptionsDialog::updateProblems() { problems_->setText(problems()); }

}  // namespace flexdyn::workbench
