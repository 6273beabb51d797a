#pragma once
// The workbench window: one Document, the topology graph (central), and docks for the model
// tree, the property editor, the diagnostics and the undo history. It wires views to the
// document and keeps one shared selection (graph, tree, diagnostics and property editor show
// the same item). Edits go through GraphEditController and FileController.
#include <QMainWindow>

#include "app/workbench/document.h"

class QDockWidget;
class QStackedWidget;
class QTabWidget;
class QUndoView;
class QMenu;

namespace flexdyn::widgets {
class DiagnosticsView;
class ModelTree;
class PropertyForm;
class TopologyScene;
class TopologyView;
}  // namespace flexdyn::widgets

namespace flexdyn::view3d {
class View3dPanel;
}  // namespace flexdyn::view3d

namespace flexdyn::workbench {

class Autosaver;
class View3dLink;
class FileController;
class GraphEditController;
class AnalysisDocks;
class RunDocks;
class StartPage;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  /// `autosave_ms` <= 0: no autosave.
  MainWindow(const QString& samples_dir, int autosave_ms, QWidget* parent = nullptr);
  ~MainWindow() override;

  Document* document() { return document_; }
  FileController* files() { return files_; }
  GraphEditController* graphEdits() { return graph_edits_; }
  Autosaver* autosaver() { return autosaver_; }
  widgets::TopologyScene* topologyScene() { return scene_; }
  widgets::TopologyView* topologyView() { return view_; }
  widgets::ModelTree* modelTree() { return tree_; }
  widgets::PropertyForm* propertyForm() { return form_; }
  widgets::DiagnosticsView* diagnosticsView() { return diagnostics_; }
  StartPage* startPage() { return start_page_; }
  RunDocks* runDocks() { return run_docks_; }
  AnalysisDocks* analysisDocks() { return analysis_docks_; }
  view3d::View3dPanel* view3dPanel() { return view3d_panel_; }
  View3dLink* view3dLink() { return view3d_link_; }
  /// The central tabs: 0 topology graph, 1 3-D view.
  QTabWidget* centralTabs() { return central_tabs_; }

  /// The shared selection: shows `item` everywhere and focuses `field_key` in the editor.
  void select(const io::SpecItem& item, const std::string& field_key = std::string());
  io::SpecItem selectedItem() const { return selected_; }
  void showStartPage(bool show);

 protected:
  void closeEvent(QCloseEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

 private:
  void createDocks();
  void createActions();
  void rebuildRecentMenu();
  void onSpecChanged();
  void onCompiled();
  void updateTitle();
  void selectFromGraph(const QString& kind, const QString& name);
  void onFieldEdited(const io::SpecItem& item, const io::FieldDescriptor* field,
                     const io::FieldValue& value, int session);
  void selectDiagnostic(const QString& field_path);

  Document* document_;
  QString samples_dir_;
  int autosave_ms_ = 0;
  FileController* files_ = nullptr;
  GraphEditController* graph_edits_ = nullptr;
  Autosaver* autosaver_ = nullptr;
  QStackedWidget* central_ = nullptr;
  StartPage* start_page_ = nullptr;
  widgets::TopologyScene* scene_ = nullptr;
  widgets::TopologyView* view_ = nullptr;
  widgets::ModelTree* tree_ = nullptr;
  widgets::PropertyForm* form_ = nullptr;
  widgets::DiagnosticsView* diagnostics_ = nullptr;
  QUndoView* undo_view_ = nullptr;
  RunDocks* run_docks_ = nullptr;
  AnalysisDocks* analysis_docks_ = nullptr;
  view3d::View3dPanel* view3d_panel_ = nullptr;
  View3dLink* view3d_link_ = nullptr;
  QTabWidget* central_tabs_ = nullptr;
  QMenu* recent_menu_ = nullptr;
  QMenu* view_menu_ = nullptr;
  io::SpecItem selected_{io::SpecSection::kModel, -1};
  bool has_selection_ = false;
  bool selecting_ = false;
};

}  // namespace flexdyn::workbench
