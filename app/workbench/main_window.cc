#include "app/workbench/main_window.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QScrollArea>
#include <QSettings>
#include <QStackedWidget>
#include <QStatusBar>
#include <QTabWidget>
#include <QTimer>
#include <QToolBar>
#include <QUndoView>

#include "app/workbench/analysis_docks.h"
#include "app/workbench/autosave.h"
#include "app/workbench/cli_commands.h"
#include "app/workbench/file_controller.h"
#include "app/workbench/graph_edit_controller.h"
#include "app/workbench/linearization_panel.h"
#include "app/workbench/run_docks.h"
#include "app/workbench/run_panel.h"
#include "app/workbench/spec_commands.h"
#include "app/workbench/view3d_link.h"
#include "app/workbench/start_page.h"
#include "widgets/diagnostics_view.h"
#include "widgets/analysis/root_locus_widget.h"
#include "widgets/model_tree.h"
#include "widgets/property_form.h"
#include "widgets/topology_scene.h"
#include "widgets/view3d/view3d_panel.h"

namespace flexdyn::workbench {

using io::SpecItem;
using io::SpecSection;

MainWindow::MainWindow(const QString& samples_dir, int autosave_ms, QWidget* parent)
    : QMainWindow(parent), document_(new Document(this)), samples_dir_(samples_dir),
      autosave_ms_(autosave_ms) {
  setObjectName("FlexDynMainWindow");
  setAcceptDrops(true);
  scene_ = new widgets::TopologyScene(this);
  view_ = new widgets::TopologyView(scene_);
  start_page_ = new StartPage(samples_dir);
  view3d_panel_ = new view3d::View3dPanel;
  central_tabs_ = new QTabWidget;
  central_tabs_->setDocumentMode(true);
  central_tabs_->addTab(view_, tr("Topology"));
  central_tabs_->addTab(view3d_panel_, tr("3-D view"));
  central_ = new QStackedWidget;
  central_->addWidget(start_page_);
  central_->addWidget(central_tabs_);
  setCentralWidget(central_);

  files_ = new FileController(document_, this);
  graph_edits_ = new GraphEditController(document_, scene_, this);
  if (autosave_ms > 0) autosaver_ = new Autosaver(document_, autosave_ms, QString(), this);
  createDocks();
  createActions();
  run_docks_ = new RunDocks(document_, this);
  tabifyDockWidget(findChild<QDockWidget*>("diagnosticsDock"), run_docks_->runsDock());
  analysis_docks_ = new AnalysisDocks(document_, run_docks_->runs(), this);
  // The right column holds one tab group: editing, analysis and the run plots.
  QDockWidget* properties = findChild<QDockWidget*>("propertiesDock");
  for (QDockWidget* d : analysis_docks_->docks() + run_docks_->docks())
    if (d != run_docks_->runsDock()) tabifyDockWidget(properties, d);
  properties->raise();
  for (QDockWidget* d : run_docks_->docks() + analysis_docks_->docks())
    view_menu_->addAction(d->toggleViewAction());
  view3d_link_ = new View3dLink(document_, run_docks_, analysis_docks_, view3d_panel_, this);
  // "Linearize here": the selected run's state at the time cursor of the plots or the 3-D view.
  QAction* linearize_here = new QAction(tr("Linearize at the &time cursor of the selected run"), this);
  linearize_here->setShortcut(QKeySequence(Qt::SHIFT | Qt::Key_F6));
  connect(linearize_here, &QAction::triggered, this, [this] {
    const int run = run_docks_->runPanel()->currentRun();
    if (run == 0 || !analysis_docks_->linearizationPanel()->linearizeAtRun(run, run_docks_->time()))
      statusBar()->showMessage(tr("Select a finished run of this model in the Runs dock first"), 8000);
  });
  for (QMenu* menu : menuBar()->findChildren<QMenu*>())
    if (menu->title() == tr("&Analysis")) menu->addAction(linearize_here);
  // Picking a mode shows it in 3-D.
  connect(analysis_docks_, &AnalysisDocks::modeSelected, this, [this] { central_tabs_->setCurrentWidget(view3d_panel_); });
  connect(analysis_docks_->rootLocus(), &widgets::RootLocusWidget::closedLoopPoleSelected, this,
          [this] { central_tabs_->setCurrentWidget(view3d_panel_); });

  connect(document_, &Document::replaced, this, [this] {
    has_selection_ = false;
    QMetaObject::invokeMethod(view_, &widgets::TopologyView::fitGraph, Qt::QueuedConnection);
  });
  connect(document_, &Document::specChanged, this, &MainWindow::onSpecChanged);
  connect(document_, &Document::compiled, this, &MainWindow::onCompiled);
  connect(document_, &Document::pathChanged, this, &MainWindow::updateTitle);
  connect(document_, &Document::dirtyChanged, this, &MainWindow::updateTitle);
  connect(files_, &FileController::message, this, [this](const QString& m) { statusBar()->showMessage(m, 8000); });
  connect(graph_edits_, &GraphEditController::message, this, [this](const QString& m) { statusBar()->showMessage(m, 8000); });
  connect(graph_edits_, &GraphEditController::itemCreated, this, [this](const SpecItem& item) { select(item); });
  connect(files_, &FileController::recentFilesChanged, this, &MainWindow::rebuildRecentMenu);
  connect(scene_, &widgets::TopologyScene::selectionRequested, this, &MainWindow::selectFromGraph);
  connect(start_page_, &StartPage::openRequested, this, [this](const QString& path) {
    if (files_->open(path)) showStartPage(false);
  });
  connect(start_page_, &StartPage::newRequested, this, [this] {
    files_->newDocument();
    showStartPage(false);
  });
  rebuildRecentMenu();
  onSpecChanged();
  updateTitle();
  QSettings settings;
  restoreGeometry(settings.value("window/geometry").toByteArray());
  if (!restoreState(settings.value("window/state").toByteArray())) {
    // First start: dock sizes that fit the contents, applied once the window has its size.
    QTimer::singleShot(0, this, [this] {
      resizeDocks({findChild<QDockWidget*>("modelDock")}, {230}, Qt::Horizontal);
      resizeDocks({findChild<QDockWidget*>("propertiesDock")}, {width() * 2 / 5}, Qt::Horizontal);
      resizeDocks({run_docks_->runsDock()}, {170}, Qt::Vertical);
    });
  }
}

MainWindow::~MainWindow() = default;

void MainWindow::createDocks() {
  auto dock = [this](const QString& title, const QString& name, QWidget* widget, Qt::DockWidgetArea area) {
    auto* d = new QDockWidget(title, this);
    d->setObjectName(name);
    d->setWidget(widget);
    addDockWidget(area, d);
    return d;
  };
  tree_ = new widgets::ModelTree;
  dock("Model", "modelDock", tree_, Qt::LeftDockWidgetArea);
  form_ = new widgets::PropertyForm;
  auto* scroll = new QScrollArea;
  scroll->setWidget(form_);
  scroll->setWidgetResizable(true);
  scroll->setMinimumWidth(460);
  QDockWidget* properties = dock("Properties", "propertiesDock", scroll, Qt::RightDockWidgetArea);
  diagnostics_ = new widgets::DiagnosticsView;
  QDockWidget* diagnostics = dock("Diagnostics", "diagnosticsDock", diagnostics_, Qt::BottomDockWidgetArea);
  resizeDocks({diagnostics}, {150}, Qt::Vertical);
  undo_view_ = new QUndoView(document_->undoStack());
  undo_view_->setEmptyLabel("<opened>");
  QDockWidget* history = dock("Undo history", "undoDock", undo_view_, Qt::RightDockWidgetArea);
  tabifyDockWidget(properties, history);
  properties->raise();

  connect(tree_, &widgets::ModelTree::itemSelected, this, [this](const SpecItem& item) { select(item); });
  connect(tree_, &widgets::ModelTree::itemActionRequested, this, [this](const SpecItem& item, const QString& action) {
    if (action == "delete") return graph_edits_->deleteItem(item, true);
    if (action == "controller") return graph_edits_->addController();
    if (action.startsWith("block:")) return graph_edits_->addBlock(item.index, action.mid(6));
    if (action.startsWith("type:")) return graph_edits_->setBlockType(item, action.mid(5));
    const QString body = QString::fromStdString(io::ItemName(document_->spec(), item));
    if (action == "sensor") graph_edits_->addSensor(body);
    if (action == "wheel") graph_edits_->addWheel(body);
    if (action == "shape") graph_edits_->addShape(body);
  });
  connect(form_, &widgets::PropertyForm::fieldEdited, this,
          [this](const SpecItem& item, const io::FieldDescriptor* field, const io::FieldValue& value, int session) {
            // A block's type resets its parameters: a whole-spec edit, so that undo restores them.
            if (item.section == SpecSection::kControllerBlock && field->key == "type")
              return graph_edits_->setBlockType(item, QString::fromStdString(std::get<std::string>(value)));
            onFieldEdited(item, field, value, session);
          });
  connect(form_, &widgets::PropertyForm::inputError, this, [this](const QString& m) {
    if (!m.isEmpty()) statusBar()->showMessage(m, 8000);
  });
  connect(diagnostics_, &widgets::DiagnosticsView::diagnosticActivated, this, &MainWindow::selectDiagnostic);
}

void MainWindow::createActions() {
  QMenu* file = menuBar()->addMenu("&File");
  file->addAction("&New", this, [this] {
    files_->newDocument();
    showStartPage(false);
  }, QKeySequence::New);
  file->addAction("&Open...", this, [this] {
    files_->openDialog();
    if (!document_->path().isEmpty()) showStartPage(false);
  }, QKeySequence::Open);
  recent_menu_ = file->addMenu("Open &recent");
  file->addAction("&Save", files_, &FileController::save, QKeySequence::Save);
  file->addAction("Save &as...", files_, &FileController::saveAs, QKeySequence::SaveAs);
  file->addAction("Re&vert", files_, &FileController::revert);
  file->addAction("&Export YAML (all inline)...", this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, "Export YAML", QString(), "YAML (*.yaml)");
    if (!path.isEmpty()) files_->exportYaml(path);
  });
  file->addAction("&Command lines...", this, [this] {
    QMessageBox box(QMessageBox::Information, "flexdyn-cli command lines",
                    "These commands run this model headless (save it first):", QMessageBox::Close, this);
    box.setDetailedText(CliCommandLines(document_->spec(), document_->path()));
    box.exec();
  });
  file->addAction("New &window", this, [this] {
    auto* window = new MainWindow(samples_dir_, autosave_ms_);
    window->setAttribute(Qt::WA_DeleteOnClose);
    window->show();
  });
  file->addSeparator();
  file->addAction("&Quit", this, &QWidget::close, QKeySequence::Quit);

  QMenu* edit = menuBar()->addMenu("&Edit");
  QAction* undo = document_->undoStack()->createUndoAction(this, "&Undo");
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = document_->undoStack()->createRedoAction(this, "&Redo");
  redo->setShortcut(QKeySequence::Redo);
  edit->addAction(undo);
  edit->addAction(redo);
  edit->addSeparator();
  auto selected_body = [this]() -> QString {
    if (!has_selection_) return QString();
    const ModelSpec& spec = document_->spec();
    if (selected_.section == SpecSection::kBody) return QString::fromStdString(spec.bodies[selected_.index].name);
    return QString();
  };
  QAction* add_body = edit->addAction("Add &body", this, [this] {
    graph_edits_->addBody(view_->mapToScene(view_->viewport()->rect().center()));
    showStartPage(false);
  });
  add_body->setShortcut(QKeySequence("Ctrl+B"));
  QAction* add_sensor = edit->addAction("Add &sensor to the selected body", this, [this, selected_body] {
    if (!selected_body().isEmpty()) graph_edits_->addSensor(selected_body());
  });
  QAction* add_wheel = edit->addAction("Add &wheel to the selected body", this, [this, selected_body] {
    if (!selected_body().isEmpty()) graph_edits_->addWheel(selected_body());
  });
  add_wheel->setShortcut(QKeySequence("Ctrl+W"));
  QAction* add_shape = edit->addAction("Add 3-D &shape to the selected body", this, [this, selected_body] {
    if (!selected_body().isEmpty()) graph_edits_->addShape(selected_body());
  });
  edit->addAction("Add &controller", this, [this] { graph_edits_->addController(); });
  QAction* remove = edit->addAction("&Delete selected", this, [this] {
    if (has_selection_ && selected_.index >= 0) graph_edits_->deleteItem(selected_, true);
  });
  remove->setShortcut(QKeySequence::Delete);
  remove->setShortcutContext(Qt::WidgetWithChildrenShortcut);
  tree_->addAction(remove);
  QAction* tidy = edit->addAction("&Tidy layout", this, [this] {
    graph_edits_->tidy();
    view_->fitGraph();
  });

  view_menu_ = menuBar()->addMenu("&View");
  view_menu_->addAction("&Start page", this, [this] { showStartPage(true); });
  view_menu_->addAction("&Fit graph", view_, &widgets::TopologyView::fitGraph);
  view_menu_->addSeparator();
  for (QDockWidget* d : findChildren<QDockWidget*>()) view_menu_->addAction(d->toggleViewAction());

  QToolBar* bar = addToolBar("Edit");
  bar->setObjectName("editToolBar");
  bar->addAction(undo);
  bar->addAction(redo);
  bar->addSeparator();
  bar->addAction(add_body);
  bar->addAction(add_sensor);
  bar->addAction(add_wheel);
  bar->addAction(add_shape);
  bar->addAction(tidy);
}

void MainWindow::rebuildRecentMenu() {
  recent_menu_->clear();
  const QStringList recent = files_->recentFiles();
  for (const QString& path : recent)
    recent_menu_->addAction(path, this, [this, path] {
      if (files_->open(path)) showStartPage(false);
    });
  recent_menu_->setEnabled(!recent.isEmpty());
  start_page_->setRecentFiles(recent);
}

void MainWindow::showStartPage(bool show) {
  central_->setCurrentWidget(show ? static_cast<QWidget*>(start_page_) : central_tabs_);
  if (!show) view_->fitGraph();
}

void MainWindow::updateTitle() {
  setWindowTitle(QString("%1%2 - FlexDyn").arg(document_->displayName(), document_->isDirty() ? " *" : ""));
}

void MainWindow::onSpecChanged() {
  const ModelSpec& spec = document_->spec();
  tree_->setSpec(spec);
  if (!has_selection_ && !spec.bodies.empty()) {  // a model was opened: show its first body
    select({SpecSection::kBody, 0});
    return;
  }
  if (has_selection_ && (selected_.index < io::SectionSize(spec, selected_.section))) {
    form_->showItem(spec, selected_);
  } else {
    has_selection_ = false;
    form_->clearItem();
  }
}

void MainWindow::onCompiled() {
  const Diagnostics& diags = document_->diagnostics();
  diagnostics_->setDiagnostics(diags);
  const std::shared_ptr<const Model> model = document_->model();
  statusBar()->showMessage(
      model ? QString("Model compiles: %1 bodies, %2 hinges, %3 states%4")
                  .arg(model->num_bodies()).arg(model->num_hinges()).arg(model->num_states())
                  .arg(diags.num_warnings() ? QString(", %1 warning(s)").arg(diags.num_warnings()) : "")
            : QString("%1 error(s): the model cannot run until they are fixed").arg(diags.num_errors()));
  if (!has_selection_) return;
  const std::string path = io::ItemPath(document_->spec(), selected_);
  QStringList messages;
  for (const Diagnostic& d : diags.items())
    if (d.severity != Severity::kNote && d.field.compare(0, path.size(), path) == 0)
      messages << QString::fromStdString(d.message);
  form_->setMessages(messages);
}

void MainWindow::select(const SpecItem& item, const std::string& field_key) {
  if (selecting_) return;
  selecting_ = true;
  selected_ = item;
  has_selection_ = true;
  const ModelSpec& spec = document_->spec();
  tree_->selectItem(item);
  const QString name = QString::fromStdString(io::ItemName(spec, item));
  if (item.section == SpecSection::kBody) scene_->selectItem("body", name);
  else if (item.section == SpecSection::kHinge) scene_->selectItem("hinge", name);
  else scene_->selectItem("", "");
  form_->showItem(spec, item);
  onCompiled();  // the item's messages
  if (!field_key.empty()) {
    std::string key = field_key;
    if (!form_->editorFor(key))
      for (const io::FieldDescriptor& f : io::SectionFields(item.section))
        if (f.key.compare(0, key.size(), key) == 0) {
          key = f.key;
          break;
        }
    form_->focusField(key);
  }
  selecting_ = false;
}

void MainWindow::selectFromGraph(const QString& kind, const QString& name) {
  const SpecSection section = kind == "body" ? SpecSection::kBody : SpecSection::kHinge;
  if (kind.isEmpty()) return;
  const int n = io::SectionSize(document_->spec(), section);
  for (int i = 0; i < n; ++i)
    if (io::ItemName(document_->spec(), {section, i}) == name.toStdString()) return select({section, i});
}

void MainWindow::selectDiagnostic(const QString& field_path) {
  SpecItem item;
  std::string key;
  if (io::ResolveFieldPath(document_->spec(), field_path.toStdString(), &item, &key)) select(item, key);
}

void MainWindow::onFieldEdited(const SpecItem& item, const io::FieldDescriptor* field,
                               const io::FieldValue& value, int session) {
  if (field->key == "name" && item.section != SpecSection::kModel) {
    graph_edits_->rename(item, QString::fromStdString(std::get<std::string>(value)));
    return;
  }
  PushFieldEdit(document_, item, *field, value, session);
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!files_->maybeDiscard()) {
    event->ignore();
    return;
  }
  QSettings settings;
  settings.setValue("window/geometry", saveGeometry());
  settings.setValue("window/state", saveState());
  event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  if (event->mimeData()->hasUrls()) event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
  for (const QUrl& url : event->mimeData()->urls())
    if (url.isLocalFile() && files_->open(url.toLocalFile())) {
      showStartPage(false);
      break;
    }
}

}  // namespace flexdyn::workbench
