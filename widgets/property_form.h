#pragma once
// The property editor: a form generated from the field descriptions of one spec section
// (io::SectionFields), the way ParaView builds panels from proxy descriptions. It shows the
// item's values and reports edits through fieldEdited(); it never changes the spec itself.
#include <QWidget>

#include "core/io/spec_fields.h"

class QFormLayout;
class QLabel;
class QVBoxLayout;

namespace flexdyn::widgets {

class MatrixEditor;

class PropertyForm : public QWidget {
  Q_OBJECT
 public:
  explicit PropertyForm(QWidget* parent = nullptr);

  /// Shows `item` of `spec` (rebuilds the form if the item or its set of fields changed, else
  /// refreshes the values in place without emitting anything). section kModel with index -1
  /// and no `spec` fields shows nothing.
  void showItem(const ModelSpec& spec, const io::SpecItem& item);
  void clearItem();
  /// Messages about the item (the compiler's diagnostics), shown above the fields.
  void setMessages(const QStringList& messages);
  io::SpecItem item() const { return item_; }
  bool hasItem() const { return has_item_; }
  /// The editor widget of a field (for tests): QuantitySpinBox, QLineEdit, QComboBox, QCheckBox,
  /// for kVector3 a QWidget holding three QuantitySpinBox, for functions a TimeFunctionEditor.
  QWidget* editorFor(const std::string& key) const;
  /// Selects and focuses the editor of a field (a diagnostic was clicked).
  void focusField(const std::string& key);
  /// The table editor of a kMatrix field, opened (window-modal, not blocking) as its "Edit as
  /// table" button does; accepting it emits fieldEdited once. Null if the field is not shown.
  MatrixEditor* openMatrixEditor(const std::string& key);
  /// Loads a side file into a kMatrix field with a file picker, as typing `path` in its path box
  /// does: the reader's checks; a bad file is reported (inputError, the field's status line) and
  /// not applied. Returns whether the file was applied.
  bool loadSideFile(const std::string& key, const QString& path);

 signals:
  /// The user set a field. `session` > 0: part of a continuing drag (merge).
  void fieldEdited(const io::SpecItem& item, const io::FieldDescriptor* field,
                   const io::FieldValue& value, int session);
  void inputError(const QString& message);

 private:
  void rebuild(const ModelSpec& spec);
  void discardBody();
  void refresh(const ModelSpec& spec);
  QWidget* makeEditor(const io::FieldDescriptor& field, const ModelSpec& spec);
  QWidget* makeTextEditor(const io::FieldDescriptor* field);
  QWidget* makeMatrixEditor(const io::FieldDescriptor* field);
  const io::FieldDescriptor* shownField(const std::string& key) const;
  std::vector<const io::FieldDescriptor*> applicableFields(const ModelSpec& spec) const;

  io::SpecItem item_;
  /// The spec last shown (the Document's, which outlives the form's use of it); for checks that
  /// depend on the item (a vector of N modes) and for the matrix editors' current values.
  const ModelSpec* spec_ = nullptr;
  bool has_item_ = false;
  bool refreshing_ = false;
  std::vector<const io::FieldDescriptor*> fields_;
  std::vector<QWidget*> editors_;
  QLabel* title_ = nullptr;
  QLabel* messages_ = nullptr;
  QWidget* body_ = nullptr;
  QVBoxLayout* layout_ = nullptr;
};

}  // namespace flexdyn::widgets
