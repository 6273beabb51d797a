#pragma once
// MAT-files through matio (docs/linear-analysis.md "Files"): MATLAB Level 5 (compressed or not,
// as MATLAB/Octave `save -v7`/`-v6` and SciPy `savemat` write them) and v7.3 (HDF5, MATLAB/Octave
// `save -v7.3`) for reading; Level 5 compressed (the default) or v7.3 for writing.
//
// Only what FlexDyn exchanges is read: real full numeric matrices (any numeric class or logical,
// converted to double), char matrices (rows as strings) and cell arrays of strings. Every other
// variable (sparse, complex, struct, object, function handle, nested cells, > 2 dimensions) is
// listed with a note saying what it is, so the caller can name it in a diagnostic; its data are
// never read. Sizes are known before any data are read (MatFileReader::Find), so callers check
// them against each other before anything is allocated.
//
// Untrusted input: matio recurses into cells and structs, so before it sees a Level 5 file a
// streaming scan of the element headers (no recursion, no allocation beyond a few bytes) refuses
// containers nested more than kMaxMatNesting deep and records for every numeric variable whether
// its stored data match its declared dimensions (negative, huge or inconsistent dimensions).

#include <Eigen/Core>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/model/diagnostics.h"

namespace flexdyn::io {

/// File format of a written MAT-file.
enum class MatVersion {
  kV5,   ///< MATLAB Level 5 with zlib-compressed variables (MATLAB `save -v7`; SciPy loadmat reads it)
  kV73,  ///< MATLAB v7.3 (HDF5; MATLAB `save -v7.3`; h5py or mat73 read it, SciPy loadmat does not)
};

/// Parses "5", "7" (both Level 5 compressed) or "7.3"; false for anything else.
bool ParseMatVersion(const std::string& text, MatVersion* version);

/// Containers (cells, structs) nested deeper than this are refused before matio reads the file.
constexpr int kMaxMatNesting = 8;
/// Numeric variables with more entries than this (8 GiB of doubles) are refused before reading.
constexpr double kMaxMatEntries = 1.0e9;

/// One variable of a MAT-file.
struct MatVariable {
  enum class Kind { kNumeric, kChar, kCell, kOther };
  Kind kind = Kind::kOther;
  long rows = 0, cols = 0;           ///< declared dimensions (of a 2-D array)
  Eigen::MatrixXd value;             ///< kNumeric (converted to double), when read
  std::vector<std::string> strings;  ///< kChar rows (trailing blanks removed) or kCell strings
  std::string note;                  ///< kOther (or a corrupt variable): what it is / what is wrong
  bool corrupt = false;              ///< the declared sizes do not match the stored data
};

/// Reads a MAT-file's variables: first their names, classes and sizes (Open), then the data of
/// the variables asked for (ReadNumeric, ReadStrings). Diagnostics name the file and variable.
class MatFileReader {
 public:
  MatFileReader();
  ~MatFileReader();
  MatFileReader(const MatFileReader&) = delete;
  MatFileReader& operator=(const MatFileReader&) = delete;

  /// Opens `path` and lists its variables (no data read). False, with a diagnostic, when the
  /// file cannot be opened, is not a MAT-file or is corrupt.
  bool Open(const std::string& path, Diagnostics* diagnostics);
  const std::string& path() const { return path_; }
  /// "Level 5" or "v7.3 (HDF5)" (or "Level 4").
  std::string FormatName() const;

  /// The variable's kind and declared size (no data), or nullptr if the file has none by that name.
  const MatVariable* Find(const std::string& name) const;
  const std::vector<MatVariable>& variables() const { return variables_; }
  const std::vector<std::string>& names() const { return names_; }

  /// Reads a kNumeric variable as doubles. False (diagnostic with field `name`) if it is
  /// missing, not numeric, corrupt, larger than kMaxMatEntries or matio cannot read it.
  bool ReadNumeric(const std::string& name, Eigen::MatrixXd* value, Diagnostics* diagnostics);
  /// Reads a char matrix (rows) or a cell array of char strings (column-major order).
  bool ReadStrings(const std::string& name, std::vector<std::string>* strings,
                   Diagnostics* diagnostics);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string path_;
  std::vector<std::string> names_;
  std::vector<MatVariable> variables_;
};

/// Reads every variable that FlexDyn can read (numeric, char, cell of strings) with its data;
/// the others are listed with their note. False on an unreadable or corrupt file.
bool ReadMatFile(const std::string& path, std::map<std::string, MatVariable>* variables,
                 Diagnostics* diagnostics);

/// Writes a MAT-file to a temporary beside `path`, then renames it over `path` (a reader never
/// sees half a file). Variables are added in order; Commit() closes and renames.
class MatFileWriter {
 public:
  MatFileWriter(const std::string& path, MatVersion version);
  ~MatFileWriter();  ///< removes the temporary if Commit() was not reached
  MatFileWriter(const MatFileWriter&) = delete;
  MatFileWriter& operator=(const MatFileWriter&) = delete;

  /// Each returns false and sets *error (naming the file and variable) on failure.
  bool Open(std::string* error);
  bool WriteNumeric(const std::string& name, const Eigen::MatrixXd& value, std::string* error);
  /// A char matrix with one row per string, padded with blanks (MATLAB `char({...})`).
  bool WriteCharMatrix(const std::string& name, const std::vector<std::string>& rows,
                       std::string* error);
  /// A 1 x n cell array of char row vectors (MATLAB `{'a', 'b'}`).
  bool WriteCellStrings(const std::string& name, const std::vector<std::string>& strings,
                        std::string* error);
  bool Commit(std::string* error);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace flexdyn::io
