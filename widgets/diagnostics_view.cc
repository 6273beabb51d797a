#include "widgets/diagnostics_view.h"

#include <QApplication>
#include <QHeaderView>
#include <QStyle>

namespace flexdyn::widgets {

DiagnosticsView::DiagnosticsView(QWidget* parent) : QTreeWidget(parent) {
  setHeaderLabels({"Message", "Field", "Location"});
  setRootIsDecorated(false);
  setWordWrap(true);
  header()->setStretchLastSection(false);
  header()->setSectionResizeMode(0, QHeaderView::Stretch);
  connect(this, &QTreeWidget::itemClicked, this, [this](QTreeWidgetItem* item) {
    emit diagnosticActivated(item->data(0, Qt::UserRole).toString());
  });
}

void DiagnosticsView::setDiagnostics(const Diagnostics& diagnostics) {
  clear();
  QStyle* style = QApplication::style();
  for (const Diagnostic& d : diagnostics.items()) {
    const QStyle::StandardPixmap icon = d.severity == Severity::kError     ? QStyle::SP_MessageBoxCritical
                                        : d.severity == Severity::kWarning ? QStyle::SP_MessageBoxWarning
                                                                           : QStyle::SP_MessageBoxInformation;
    QString message = QString::fromStdString(d.message);
    if (!d.hint.empty()) message += QString::fromStdString(" (" + d.hint + ")");
    QString location;
    if (!d.loc.file.empty() && d.loc.line > 0)
      location = QString("%1:%2").arg(QString::fromStdString(d.loc.file).section('/', -1)).arg(d.loc.line);
    auto* item = new QTreeWidgetItem(this, {message, QString::fromStdString(d.field), location});
    item->setIcon(0, style->standardIcon(icon));
    item->setData(0, Qt::UserRole, QString::fromStdString(d.field));
    item->setToolTip(0, QString::fromStdString(Diagnostics::Format(d)));
  }
}

}  // namespace flexdyn::widgets
