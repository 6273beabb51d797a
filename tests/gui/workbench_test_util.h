#pragma once
// Shared pieces of the workbench GUI tests: the test main (offscreen fallback, isolated
// settings), sample paths, waiting for the compile worker, and mouse events with held buttons
// (QTest::mouseMove carries none, so drags are built from QMouseEvents).
#include <QApplication>
#include <QDir>
#include <QAbstractButton>
#include <QLineEdit>
#include <QMessageBox>
#include <QMouseEvent>
#include <QStandardPaths>
#include <QSurfaceFormat>
#include <QVTKOpenGLNativeWidget.h>
#include <QtTest>

#include "app/workbench/document.h"
#include "app/workbench/main_window.h"
#include "widgets/model_tree.h"

namespace flexdyn::workbench::test {

inline QString SamplePath(const QString& name) {
  return QStringLiteral(FLEXDYN_SOURCE_DIR) + "/samples/" + name;
}

inline QStringList SampleFiles() {
  QStringList files;
  for (const QFileInfo& f : QDir(QStringLiteral(FLEXDYN_SOURCE_DIR) + "/samples").entryInfoList({"*.yaml"}, QDir::Files, QDir::Name))
    files << f.absoluteFilePath();
  return files;
}

inline QString ScratchDir(const QString& name) {
  const QString dir = QStringLiteral(FLEXDYN_GUI_SCRATCH_DIR) + "/" + name;
  QDir(dir).removeRecursively();
  QDir().mkpath(dir);
  return dir;
}

/// Waits until the document's newest spec is compiled.
inline bool WaitCompiled(Document* document, int timeout_ms = 10000) {
  return QTest::qWaitFor([document] { return !document->isCompiling(); }, timeout_ms);
}

/// The line edit inside a spin box (QAbstractSpinBox::lineEdit() is protected).
inline QLineEdit* LineEditOf(QWidget* box) { return box->findChild<QLineEdit*>(); }

inline void SendMouse(QWidget* target, QEvent::Type type, const QPoint& pos, Qt::MouseButton button,
                      Qt::MouseButtons buttons) {
  QMouseEvent event(type, pos, target->mapToGlobal(pos), button, buttons, Qt::NoModifier);
  QApplication::sendEvent(target, &event);
}

/// A left-button drag from `from` to `to` in `steps` moves, button held throughout.
inline void Drag(QWidget* target, const QPoint& from, const QPoint& to, int steps = 8) {
  SendMouse(target, QEvent::MouseButtonPress, from, Qt::LeftButton, Qt::LeftButton);
  for (int i = 1; i <= steps; ++i) {
    const QPoint p = from + (to - from) * i / steps;
    SendMouse(target, QEvent::MouseMove, p, Qt::NoButton, Qt::LeftButton);
  }
  SendMouse(target, QEvent::MouseButtonRelease, to, Qt::LeftButton, Qt::NoButton);
}

/// Clicks the given button of the next modal message box that opens (e.g. a delete prompt).
inline void AnswerNextMessageBox(QMessageBox::StandardButton answer) {
  QTimer::singleShot(0, [answer] {
    // A box that never opens leaves the caller's own checks of the answer's effect to fail.
    if (!QTest::qWaitFor([] { return QApplication::activeModalWidget() != nullptr; }, 3000))
      qWarning("AnswerNextMessageBox: no modal message box within 3 s");
    if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget()))
      box->button(answer)->click();
  });
}

/// A shown window with a sample open and compiled (nullptr if that fails). Qt's active window is
/// set: focus and shortcuts need it, and without a window manager (Xvfb) nothing activates it.
inline std::unique_ptr<MainWindow> OpenSampleWindow(const QString& name, const QSize& size = QSize(1400, 900)) {
  auto window = std::make_unique<MainWindow>(QString(), 0);
  window->resize(size);
  window->show();
  if (!QTest::qWaitForWindowExposed(window.get())) return nullptr;
  QApplication::setActiveWindow(window.get());
  Diagnostics diagnostics;
  if (!window->document()->load(SamplePath(name), &diagnostics)) return nullptr;
  window->showStartPage(false);
  if (!WaitCompiled(window->document())) return nullptr;
  return window;
}

/// Clicks the model-tree item with this text (selects it everywhere). False if there is none.
inline bool ClickTreeItem(MainWindow* window, const QString& text) {
  QTreeWidget* tree = window->modelTree();
  const QList<QTreeWidgetItem*> items = tree->findItems(text, Qt::MatchExactly | Qt::MatchRecursive);
  if (items.isEmpty()) return false;
  tree->scrollToItem(items.front());
  QTest::mouseClick(tree->viewport(), Qt::LeftButton, {}, tree->visualItemRect(items.front()).center());
  return true;
}

inline int RunTest(QObject* test, int argc, char** argv) {
  QStandardPaths::setTestModeEnabled(true);  // settings and recovery files in a test location
  QApplication::setOrganizationName("FlexDynTest");
  QApplication::setApplicationName("flexdyn-test");
  return QTest::qExec(test, argc, argv);
}

}  // namespace flexdyn::workbench::test

#define FLEXDYN_WORKBENCH_TEST_MAIN(TestClass)                                                  \
  int main(int argc, char** argv) {                                                           \
    if (qEnvironmentVariableIsEmpty("DISPLAY") && qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY") && \
        qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))                                        \
      qputenv("QT_QPA_PLATFORM", "offscreen");                                                \
    QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());                \
    QApplication app(argc, argv);                                                             \
    TestClass test;                                                                           \
    return flexdyn::workbench::test::RunTest(&test, argc, argv);                              \
  }
