#pragma once
// Diagnostics for untrusted input (model files, side files, GUI forms).
// A diagnostic names the file, line, column and field path, says what is wrong and what to do.

#include <string>
#include <vector>

namespace flexdyn {

/// A position in a source file; line and column are 1-based, 0 when unknown.
struct SourceLoc {
  std::string file;
  int line = 0;
  int column = 0;
};

enum class Severity { kError, kWarning, kNote };

struct Diagnostic {
  Severity severity = Severity::kError;
  SourceLoc loc;
  std::string field;    ///< Field path, e.g. "hinges[2].q.body".
  std::string message;  ///< What is wrong.
  std::string hint;     ///< What to do about it (may be empty).
};

/// Collected diagnostics of one load/validate/compile pass.
class Diagnostics {
 public:
  void Add(Severity severity, const SourceLoc& loc, const std::string& field,
           const std::string& message, const std::string& hint = "");
  void Error(const SourceLoc& loc, const std::string& field, const std::string& message,
             const std::string& hint = "") {
    Add(Severity::kError, loc, field, message, hint);
  }
  void Warning(const SourceLoc& loc, const std::string& field, const std::string& message,
               const std::string& hint = "") {
    Add(Severity::kWarning, loc, field, message, hint);
  }
  void Note(const SourceLoc& loc, const std::string& field, const std::string& message,
            const std::string& hint = "") {
    Add(Severity::kNote, loc, field, message, hint);
  }

  bool has_errors() const;
  int num_errors() const;
  int num_warnings() const;
  const std::vector<Diagnostic>& items() const { return items_; }
  void Append(const Diagnostics& other);

  /// "file:line:col: error: field: message (hint)" -- one line per diagnostic.
  static std::string Format(const Diagnostic& d);
  std::string FormatAll() const;

 private:
  std::vector<Diagnostic> items_;
};

// Message helpers shared by every input reader.

/// 'text' for messages (long values shortened).
std::string Quote(const std::string& s);
/// "a, b, c".
std::string ListWords(const std::vector<std::string>& words);
/// Levenshtein distance.
int EditDistance(const std::string& a, const std::string& b);
/// The candidate closest to `word` if it is a likely typo (small edit distance, or the one
/// candidate sharing the longest prefix of at least 3 characters: "prism" -> "prismatic"), else "".
std::string ClosestMatch(const std::string& word, const std::vector<std::string>& candidates);
/// A value as messages show it: 10 significant digits ("1.570796327").
std::string MessageNumber(double x);
/// Letters, digits, '_' and '-', starting with a letter or '_'.
bool IsValidName(const std::string& name);

}  // namespace flexdyn
