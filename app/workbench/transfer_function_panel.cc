#include "app/workbench/transfer_function_panel.h"

#include "widgets/analysis/s_plane_plot.h"

#include <QComboBox>
#include <QCompleter>
#include <QFontDatabase>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QVBoxLayout>

namespace flexdyn::workbench {
namespace {

QString ComplexText(const std::complex<double>& z) {
  if (z.imag() == 0.0) return QString::number(z.real(), 'g', 8);
  return QStringLiteral("%1 %2 %3j")
      .arg(z.real(), 0, 'g', 8)
      .arg(z.imag() < 0 ? QLatin1Char('-') : QLatin1Char('+'))
      .arg(std::abs(z.imag()), 0, 'g', 8);
}

QString RootList(const Eigen::VectorXcd& roots) {
  QStringList items;
  for (Eigen::Index i = 0; i < roots.size(); ++i) items << ComplexText(roots(i));
  return items.isEmpty() ? QObject::tr("(none)") : items.join(QStringLiteral("\n  "));
}

QStringList Names(const std::vector<std::string>& names) {
  QStringList list;
  for (const std::string& n : names) list << QString::fromStdString(n);
  return list;
}

// An editable combo whose completer filters by substring (long state-name lists).
QComboBox* ChannelBox() {
  auto* box = new QComboBox;
  box->setEditable(true);
  box->setInsertPolicy(QComboBox::NoInsert);
  box->completer()->setFilterMode(Qt::MatchContains);
  box->completer()->setCompletionMode(QCompleter::PopupCompletion);
  box->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  box->setMinimumContentsLength(20);
  return box;
}

}  // namespace

TransferFunctionPanel::TransferFunctionPanel(LinearAnalysis* analysis, QWidget* parent)
    : QWidget(parent), analysis_(analysis) {
  type_ = new QComboBox;
  type_->addItem(tr("Channel: input → output of the linear model"), QStringLiteral("channel"));
  const char* kTypes[] = {"I    X_ss / R_T   plant",          "II   B / X_ss     controller",
                          "III  B / R_T      open loop GH",     "IV   X_ss / R_s   open loop HG",
                          "V    Z / R_T      closed loop",      "VI   Z / R_s      closed loop, sensor noise",
                          "VII  B / R_T      quasi-open loop"};
  const char* kTypeNames[] = {"I", "II", "III", "IV", "V", "VI", "VII"};
  for (int i = 0; i < 7; ++i) type_->addItem(QString::fromUtf8(kTypes[i]), QString::fromUtf8(kTypeNames[i]));
  input_ = ChannelBox();
  output_ = ChannelBox();
  compute_button_ = new QPushButton(tr("Compute"));
  keep_button_ = new QPushButton(tr("Keep"));
  keep_button_->setToolTip(tr("Keep it in the list: checked ones are overlaid in the plots"));
  status_ = new QLabel;
  status_->setWordWrap(true);
  result_ = new QPlainTextEdit;
  result_->setReadOnly(true);
  result_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  list_ = new QListWidget;
  pole_zero_ = new widgets::SPlanePlot;
  pole_zero_->setMinimumHeight(200);

  auto* form = new QFormLayout;
  form->addRow(tr("Type"), type_);
  form->addRow(tr("Input"), input_);
  form->addRow(tr("Output"), output_);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(compute_button_);
  buttons->addWidget(keep_button_);
  buttons->addStretch(1);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addLayout(form);
  layout->addLayout(buttons);
  layout->addWidget(status_);
  auto* result_row = new QHBoxLayout;
  result_row->addWidget(result_, 1);
  result_row->addWidget(pole_zero_, 1);
  layout->addLayout(result_row, 2);
  layout->addWidget(new QLabel(tr("Kept (checked: shown in Bode, Nichols, Nyquist, root locus)")));
  layout->addWidget(list_, 1);

  connect(type_, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
          &TransferFunctionPanel::refillChannels);
  connect(analysis_, &LinearAnalysis::finished, this, [this](bool ok, const QString&) {
    if (ok) refillChannels();
  });
  connect(compute_button_, &QPushButton::clicked, this, [this]() {
    compute(type_->currentData().toString(), input_->currentText(), output_->currentText());
  });
  connect(keep_button_, &QPushButton::clicked, this, [this]() { keepCurrent(); });
  connect(list_, &QListWidget::itemChanged, this, [this]() { emit checkedChanged(); });
  refillChannels();
}

void TransferFunctionPanel::refillChannels() {
  const QString input = input_->currentText(), output = output_->currentText();
  input_->clear();
  output_->clear();
  const LinearModel* lm = analysis_->current();
  if (lm == nullptr) return;
  const QString type = type_->currentData().toString();
  if (type == QLatin1String("channel")) {
    input_->addItems(Names(lm->sys.input_names));
    output_->addItems(Names(lm->sys.output_names));
  } else if (lm->loop) {
    const linear::PlantControllerLoop& loop = *lm->loop;
    const QStringList sensors = Names(loop.sensor_names());
    const QStringList commands = Names(loop.control_output_names());
    // Inputs: R_T enters at a control output (I, III, V, VII), R_s at a sensor (II, IV, VI).
    const bool sensor_input = type == QLatin1String("II") || type == QLatin1String("IV") ||
                              type == QLatin1String("VI");
    input_->addItems(sensor_input ? sensors : commands);
    if (type == QLatin1String("I") || type == QLatin1String("IV")) {
      output_->addItems(sensors);
    } else if (type == QLatin1String("V") || type == QLatin1String("VI")) {
      output_->addItems(Names(loop.plant.state_names) + Names(loop.controller.state_names) +
                        Names(loop.plant.output_names) + Names(loop.controller.output_names));
    } else {
      output_->addItems(commands);
    }
  }
  // Keep what the user had when it still exists (re-linearizing keeps the setup).
  if (input_->findText(input) >= 0) input_->setCurrentText(input);
  if (output_->findText(output) >= 0) output_->setCurrentText(output);
}

bool TransferFunctionPanel::compute(const QString& type, const QString& input, const QString& output) {
  QString error;
  std::optional<linear::StateSpace> siso;
  if (type == QLatin1String("channel")) {
    siso = analysis_->selectChannel(input, output, &error);
  } else {
    try {
      siso = analysis_->selectTyped(linear::ParseTransferFunctionType(type.toStdString()), input,
                                    output, &error);
    } catch (const std::exception& e) {
      error = QString::fromUtf8(e.what());
    }
  }
  if (!siso) {
    status_->setStyleSheet(QStringLiteral("color: #b00020"));
    status_->setText(error);
    return false;
  }
  KeptTransferFunction kept;
  kept.type_name = type;
  kept.siso = *siso;
  kept.tf = linear::CalcTransferFunction(*siso);
  kept.operating_point = analysis_->current()->description;
  kept.label = QStringLiteral("%1: %2 → %3")
                   .arg(type, QString::fromStdString(kept.tf.input_name),
                        QString::fromStdString(kept.tf.output_name));
  current_ = std::move(kept);
  status_->setStyleSheet(QString());
  status_->setText(current_->label);
  showResult();
  emit currentChanged();
  return true;
}

void TransferFunctionPanel::showResult() {
  const linear::TransferFunction& tf = current_->tf;
  QString text;
  text += tr("G(s) = %1 -> %2 at %3\n")
              .arg(QString::fromStdString(tf.input_name), QString::fromStdString(tf.output_name),
                   current_->operating_point);
  if (tf.identically_zero) {
    text += tr("identically zero\n");
  } else {
    text += tr("root gain k_R = %1\nBode gain k_B = %2\nrelative degree %3\n"
               "%4 poles and %5 zeros at the origin\nfeedthrough D = %6\n")
                .arg(tf.root_gain, 0, 'g', 10).arg(tf.bode_gain, 0, 'g', 10)
                .arg(tf.relative_degree).arg(tf.num_origin_poles).arg(tf.num_origin_zeros)
                .arg(tf.feedthrough, 0, 'g', 10);
  }
  text += tr("poles (%1):\n  %2\n").arg(tf.poles.size()).arg(RootList(tf.poles));
  text += tr("zeros (%1):\n  %2\n").arg(tf.zeros.size()).arg(RootList(tf.zeros));
  result_->setPlainText(text);
  pole_zero_->setPoles(tf.poles);
  pole_zero_->setZeros(tf.zeros);
  pole_zero_->fitView();
}

int TransferFunctionPanel::keepCurrent() {
  if (!current_) return -1;
  kept_.push_back(*current_);
  auto* item = new QListWidgetItem(current_->label + QStringLiteral("  (") + current_->operating_point + ')');
  item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
  const QSignalBlocker block(list_);
  item->setCheckState(Qt::Checked);
  list_->addItem(item);
  emit checkedChanged();
  return static_cast<int>(kept_.size()) - 1;
}

std::vector<const KeptTransferFunction*> TransferFunctionPanel::checked() const {
  std::vector<const KeptTransferFunction*> out;
  for (int i = 0; i < list_->count() && i < static_cast<int>(kept_.size()); ++i)
    if (list_->item(i)->checkState() == Qt::Checked) out.push_back(&kept_[i]);
  return out;
}

}  // namespace flexdyn::workbench
