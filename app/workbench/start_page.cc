#include "app/workbench/start_page.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QRegularExpression>
#include <QTextStream>
#include <QVBoxLayout>

namespace flexdyn::workbench {

QString StartPage::Describe(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly | QIODevice::Text)) return QString();
  QTextStream in(&file);
  QString text;
  // The header comment's first sentence (it may wrap over several comment lines).
  while (!in.atEnd()) {
    const QString line = in.readLine().trimmed();
    if (!line.startsWith('#')) break;
    text += (text.isEmpty() ? "" : " ") + line.mid(1).trimmed();
    const int stop = text.indexOf(QRegularExpression("\\.(\\s|$)"));
    if (stop >= 0) return text.left(stop + 1);
    if (text.size() > 300) break;
  }
  return text.left(300);
}

StartPage::StartPage(const QString& samples_dir, QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  auto* title = new QLabel("<h2>FlexDyn workbench</h2><p>Dynamics and control of flexible spacecraft "
                           "with rotating parts (NASA CR-144020, DISCOS).</p>");
  layout->addWidget(title);
  auto* new_button = new QPushButton("New empty model");
  new_button->setObjectName("newModel");
  connect(new_button, &QPushButton::clicked, this, &StartPage::newRequested);
  layout->addWidget(new_button, 0, Qt::AlignLeft);
  layout->addWidget(new QLabel("<b>Recent files</b>"));
  recent_ = new QListWidget;
  recent_->setMaximumHeight(120);
  layout->addWidget(recent_);
  layout->addWidget(new QLabel("<b>Samples</b> (double-click to open)"));
  samples_ = new QListWidget;
  samples_->setObjectName("samples");
  samples_->setWordWrap(true);
  samples_->setSpacing(3);
  samples_->setAlternatingRowColors(true);
  for (const QFileInfo& f : QDir(samples_dir).entryInfoList({"*.yaml"}, QDir::Files, QDir::Name)) {
    auto* item = new QListWidgetItem(QString("%1\n%2").arg(f.completeBaseName(), Describe(f.absoluteFilePath())));
    item->setData(Qt::UserRole, f.absoluteFilePath());
    item->setToolTip(f.absoluteFilePath());
    samples_->addItem(item);
  }
  layout->addWidget(samples_, 1);
  for (QListWidget* list : {samples_, recent_})
    connect(list, &QListWidget::itemActivated, this,
            [this](QListWidgetItem* item) { emit openRequested(item->data(Qt::UserRole).toString()); });
}

void StartPage::setRecentFiles(const QStringList& files) {
  recent_->clear();
  for (const QString& f : files) {
    auto* item = new QListWidgetItem(f);
    item->setData(Qt::UserRole, f);
    recent_->addItem(item);
  }
}

}  // namespace flexdyn::workbench
