#include "core/io/mat_file.h"

#include <hdf5.h>
#include <matio.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <new>
#include <optional>

namespace flexdyn::io {
namespace {

// ------------------------------------------------------------------ matio's messages
// matio reports problems through a log function (stderr by default). They are collected per
// thread so that a diagnostic can quote them.
thread_local std::string g_matio_messages;

void CollectMatioMessage(int /*level*/, char* message) {
  if (message == nullptr) return;
  if (!g_matio_messages.empty()) g_matio_messages += "; ";
  g_matio_messages += message;
}

void InstallMatioLog() {
  static std::once_flag once;
  std::call_once(once, [] { Mat_LogInitFunc("flexdyn", CollectMatioMessage); });
  g_matio_messages.clear();
}

std::string MatioSays() {
  return g_matio_messages.empty() ? std::string() : " (matio: " + g_matio_messages + ")";
}

std::string Dims(long rows, long cols) { return std::to_string(rows) + " x " + std::to_string(cols); }

// ------------------------------------------------------------------ Level 5 header scan
// The scan reads element tags and array headers of a Level 5 file one by one (inflating
// compressed variables as a stream) and keeps an explicit stack of open containers, so neither
// nesting depth nor declared sizes can exhaust the stack or memory. It reads no numeric data.
constexpr uint32_t miINT8 = 1, miUINT8 = 2, miINT16 = 3, miUINT16 = 4, miINT32 = 5, miUINT32 = 6,
                   miSINGLE = 7, miDOUBLE = 9, miINT64 = 12, miUINT64 = 13, miMATRIX = 14,
                   miCOMPRESSED = 15, miUTF8 = 16, miUTF16 = 17, miUTF32 = 18;
constexpr uint32_t mxCELL = 1, mxSTRUCT = 2, mxOBJECT = 3, mxSPARSE = 5, mxDOUBLE = 6,
                   mxUINT64 = 15;

size_t TypeSize(uint32_t t) {
  switch (t) {
    case miINT8: case miUINT8: case miUTF8: return 1;
    case miINT16: case miUINT16: case miUTF16: return 2;
    case miINT32: case miUINT32: case miSINGLE: case miUTF32: return 4;
    case miDOUBLE: case miINT64: case miUINT64: return 8;
    default: return 0;
  }
}

struct ScanError {
  std::string message;
};

// A byte stream with a position: the file (limited to one top-level element) or its inflation.
class Source {
 public:
  virtual ~Source() = default;
  virtual void Read(void* out, size_t n) = 0;  // throws ScanError at the end of the data
  virtual void Skip(uint64_t n) = 0;
  uint64_t pos() const { return pos_; }

 protected:
  uint64_t pos_ = 0;
};

class FileSource : public Source {
 public:
  FileSource(FILE* f, uint64_t length) : f_(f), length_(length) {}
  void Read(void* out, size_t n) override {
    if (pos_ + n > length_ || std::fread(out, 1, n, f_) != n)
      throw ScanError{"the file ends in the middle of the variable"};
    pos_ += n;
  }
  void Skip(uint64_t n) override {
    if (pos_ + n > length_ || fseeko(f_, static_cast<off_t>(n), SEEK_CUR) != 0)
      throw ScanError{"the file ends in the middle of the variable"};
    pos_ += n;
  }

 private:
  FILE* f_;
  uint64_t length_;
};

class InflateSource : public Source {
 public:
  InflateSource(FILE* f, uint64_t compressed_length) : f_(f), left_(compressed_length) {
    std::memset(&z_, 0, sizeof(z_));
    if (inflateInit(&z_) != Z_OK) throw ScanError{"cannot start zlib"};
  }
  ~InflateSource() override { inflateEnd(&z_); }
  void Read(void* out, size_t n) override {
    z_.next_out = static_cast<Bytef*>(out);
    z_.avail_out = static_cast<uInt>(n);
    while (z_.avail_out > 0) {
      if (z_.avail_in == 0) {
        const size_t want = static_cast<size_t>(std::min<uint64_t>(sizeof(in_), left_));
        if (want == 0 || std::fread(in_, 1, want, f_) != want)
          throw ScanError{"the compressed variable ends early"};
        left_ -= want;
        z_.next_in = in_;
        z_.avail_in = static_cast<uInt>(want);
      }
      const int rc = inflate(&z_, Z_NO_FLUSH);
      if (rc == Z_STREAM_END && z_.avail_out > 0) throw ScanError{"the compressed variable ends early"};
      if (rc != Z_OK && rc != Z_STREAM_END && rc != Z_BUF_ERROR)
        throw ScanError{std::string("corrupt compressed data (zlib: ") + (z_.msg ? z_.msg : "error") + ")"};
    }
    pos_ += n;
  }
  void Skip(uint64_t n) override {
    unsigned char scratch[16384];
    while (n > 0) {
      const size_t k = static_cast<size_t>(std::min<uint64_t>(sizeof(scratch), n));
      Read(scratch, k);
      n -= k;
    }
  }

 private:
  FILE* f_;
  uint64_t left_;
  z_stream z_;
  unsigned char in_[16384];
};

struct Tag {
  uint32_t type = 0;
  uint32_t nbytes = 0;
  bool small = false;
  unsigned char inline_data[4] = {0, 0, 0, 0};
};

class Scanner {
 public:
  explicit Scanner(bool swap) : swap_(swap) {}

  uint32_t U32(const unsigned char* p) const {
    uint32_t v;
    std::memcpy(&v, p, 4);
    return swap_ ? __builtin_bswap32(v) : v;
  }

  Tag ReadTag(Source& s) const {
    unsigned char b[8];
    s.Read(b, 8);
    Tag t;
    const uint32_t first = U32(b);
    if ((first >> 16) != 0) {
      t.small = true;
      t.type = first & 0xFFFF;
      t.nbytes = first >> 16;
      if (t.nbytes > 4) throw ScanError{"corrupt small data element"};
      std::memcpy(t.inline_data, b + 4, 4);
    } else {
      t.type = first;
      t.nbytes = U32(b + 4);
    }
    return t;
  }

  // The data of a sub-element (at most `limit` bytes are accepted) and its padding.
  std::string ReadData(Source& s, const Tag& t, size_t limit) const {
    if (t.small) return std::string(reinterpret_cast<const char*>(t.inline_data), t.nbytes);
    if (t.nbytes > limit) throw ScanError{"an array header element is implausibly long"};
    std::string data(t.nbytes, '\0');
    if (t.nbytes > 0) s.Read(data.data(), t.nbytes);
    s.Skip((8 - t.nbytes % 8) % 8);
    return data;
  }
  void SkipData(Source& s, const Tag& t) const {
    if (!t.small) s.Skip(t.nbytes + (8 - uint64_t{t.nbytes} % 8) % 8);
  }

  // Scans the miMATRIX element of one top-level variable whose body (`length` bytes) starts at
  // the source's position. Fills *name and returns a problem, if any.
  std::optional<std::string> ScanVariable(Source& s, uint64_t length, std::string* name) const {
    struct Frame {
      uint64_t end;
      int depth;
    };
    std::vector<Frame> open;
    // one array: header, then (containers) its children follow in the stream
    auto array = [&](uint64_t end, int depth, bool top) -> std::optional<std::string> {
      const Tag flags_tag = ReadTag(s);
      const std::string flags = ReadData(s, flags_tag, 64);
      if (flags_tag.type != miUINT32 || flags.size() < 8) throw ScanError{"missing array flags"};
      const uint32_t word = U32(reinterpret_cast<const unsigned char*>(flags.data()));
      const uint32_t cls = word & 0xFF;
      const Tag dims_tag = ReadTag(s);
      const std::string dims_bytes = ReadData(s, dims_tag, 4 * 64);
      if (dims_tag.type != miINT32 || dims_bytes.size() < 8) throw ScanError{"missing dimensions"};
      std::vector<int32_t> dims(dims_bytes.size() / 4);
      for (size_t i = 0; i < dims.size(); ++i)
        dims[i] = static_cast<int32_t>(U32(reinterpret_cast<const unsigned char*>(dims_bytes.data()) + 4 * i));
      const Tag name_tag = ReadTag(s);
      const std::string nm = ReadData(s, name_tag, 4096);
      if (top) *name = nm.substr(0, nm.find('\0'));
      double numel = 1.0;
      std::string shown;
      for (int32_t d : dims) {
        shown += (shown.empty() ? "" : " x ") + std::to_string(d);
        numel *= d;
      }
      for (int32_t d : dims)
        if (d < 0) return "declares negative dimensions (" + shown + "): the file is corrupt";
      if (cls == mxCELL || cls == mxSTRUCT || cls == mxOBJECT) {
        if (depth + 1 > kMaxMatNesting) {
          return "nests cells or structs more than " + std::to_string(kMaxMatNesting) +
                 " deep, which FlexDyn does not read";
        }
        if (cls == mxOBJECT) SkipData(s, ReadTag(s));  // class name
        if (cls != mxCELL) {
          ReadData(s, ReadTag(s), 64);  // field name length
          SkipData(s, ReadTag(s));      // field names
        }
        open.push_back(Frame{end, depth + 1});
        return std::nullopt;
      }
      if (top && cls >= mxDOUBLE && cls <= mxUINT64 && s.pos() < end) {
        const Tag data = ReadTag(s);
        const size_t size = TypeSize(data.type);
        if (size == 0) return "stores its numbers as unknown data type " + std::to_string(data.type);
        const double stored = static_cast<double>(data.nbytes / size);
        if (stored != numel) {
          return "declares " + shown + " (" + std::to_string(static_cast<long long>(numel)) +
                 " entries) but stores " + std::to_string(static_cast<long long>(stored)) +
                 " numbers: the file is corrupt";
        }
      } else if (top && cls >= mxDOUBLE && cls <= mxUINT64 && numel > 0) {
        return "declares " + shown + " but stores no numbers: the file is corrupt";
      }
      return std::nullopt;  // leaf: the caller moves on to `end`
    };
    const uint64_t top_end = s.pos() + length;
    if (auto problem = array(top_end, 0, true)) return problem;
    if (open.empty()) return std::nullopt;  // not a container; nothing else to look at
    while (!open.empty()) {
      const Frame f = open.back();
      if (s.pos() >= f.end) {
        if (s.pos() > f.end) throw ScanError{"a cell or struct element runs past its parent"};
        open.pop_back();
        continue;
      }
      const Tag child = ReadTag(s);
      if (child.type != miMATRIX || child.small)
        throw ScanError{"a cell or struct holds an element that is not an array"};
      const uint64_t child_end = s.pos() + child.nbytes;
      if (child_end > f.end) throw ScanError{"a cell or struct element runs past its parent"};
      if (child.nbytes == 0) continue;
      const size_t before = open.size();
      if (auto problem = array(child_end, f.depth, false)) return problem;
      if (open.size() == before) s.Skip(child_end - s.pos());  // leaf: skip its data
    }
    return std::nullopt;
  }

 private:
  bool swap_;
};

// Problems found by the scan, per variable name; "" for a problem not tied to a variable.
struct ScanResult {
  std::map<std::string, std::string> problems;
  std::string file_problem;
};

ScanResult ScanLevel5(const std::string& path) {
  ScanResult result;
  FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) {
    result.file_problem = "cannot open the MAT-file";
    return result;
  }
  std::error_code ec;
  const uint64_t size = std::filesystem::file_size(path, ec);
  unsigned char header[128];
  if (ec || std::fread(header, 1, 128, f) != 128) {
    std::fclose(f);
    result.file_problem = "not a MAT-file (shorter than its 128-byte header)";
    return result;
  }
  uint16_t probe = 1;
  unsigned char first_byte;
  std::memcpy(&first_byte, &probe, 1);
  const bool machine_little = first_byte == 1;
  const bool file_little = header[126] == 'I' && header[127] == 'M';
  const Scanner scanner(file_little != machine_little);
  uint64_t at = 128;
  int index = 0;
  while (at + 8 <= size) {
    ++index;
    std::string name;
    try {
      if (fseeko(f, static_cast<off_t>(at), SEEK_SET) != 0) break;
      FileSource file(f, size - at);
      const Tag tag = scanner.ReadTag(file);
      const uint64_t next = at + 8 + tag.nbytes + (tag.type == miCOMPRESSED ? 0 : (8 - tag.nbytes % 8) % 8);
      if (tag.small || at + 8 + tag.nbytes > size) {
        throw ScanError{"it runs past the end of the file (the file is truncated)"};
      }
      std::optional<std::string> problem;
      if (tag.type == miCOMPRESSED) {
        InflateSource inflated(f, tag.nbytes);
        const Tag inner = scanner.ReadTag(inflated);
        if (inner.type == miMATRIX && !inner.small) problem = scanner.ScanVariable(inflated, inner.nbytes, &name);
      } else if (tag.type == miMATRIX) {
        problem = scanner.ScanVariable(file, tag.nbytes, &name);
      }
      if (problem) result.problems[name] = *problem;
      at = next;
    } catch (const ScanError& e) {
      const std::string what = name.empty() ? "variable " + std::to_string(index)
                                            : "variable '" + name + "'";
      result.file_problem = "corrupt MAT-file: " + what + ": " + e.message;
      break;
    }
  }
  std::fclose(f);
  return result;
}

// ------------------------------------------------------------------ v7.3 (HDF5) scan
// matio follows the object references of v7.3 cells and the members of struct groups
// recursively, and a reference may point back at its own cell (SIGSEGV). FlexDyn reads flat
// variables only, so the scan (HDF5 directly, one level, no recursion) refuses groups (structs,
// objects, sparse matrices) and cells whose elements are not char arrays before matio sees them.
std::string H5ClassAttribute(hid_t object) {
  if (H5Aexists(object, "MATLAB_class") <= 0) return "";
  const hid_t attr = H5Aopen(object, "MATLAB_class", H5P_DEFAULT);
  if (attr < 0) return "";
  std::string value;
  const hid_t type = H5Aget_type(attr);
  if (type >= 0 && H5Tget_class(type) == H5T_STRING && H5Tis_variable_str(type) <= 0) {
    const size_t size = H5Tget_size(type);
    if (size > 0 && size < 256) {
      std::string buffer(size, '\0');
      if (H5Aread(attr, type, buffer.data()) >= 0) value = buffer.substr(0, buffer.find('\0'));
    }
  }
  if (type >= 0) H5Tclose(type);
  H5Aclose(attr);
  return value;
}

struct H5ScanData {
  ScanResult* result;
};

// Problem of one cell dataset: its elements must be char datasets (checked one level deep).
std::optional<std::string> H5CellProblem(hid_t cell) {
  const hid_t type = H5Dget_type(cell);
  const bool refs = type >= 0 && H5Tequal(type, H5T_STD_REF_OBJ) > 0;
  if (type >= 0) H5Tclose(type);
  if (!refs) return "a cell array without object references: the file is corrupt";
  const hid_t space = H5Dget_space(cell);
  const hssize_t count = space >= 0 ? H5Sget_simple_extent_npoints(space) : -1;
  if (space >= 0) H5Sclose(space);
  if (count < 0 || count > 1000000) return "a cell array of unreadable size";
  std::vector<hobj_ref_t> elements(static_cast<size_t>(count));
  if (count > 0 && H5Dread(cell, H5T_STD_REF_OBJ, H5S_ALL, H5S_ALL, H5P_DEFAULT, elements.data()) < 0)
    return "a cell array whose references cannot be read: the file is corrupt";
  for (size_t i = 0; i < elements.size(); ++i) {
    const hid_t element = H5Rdereference2(cell, H5P_DEFAULT, H5R_OBJECT, &elements[i]);
    if (element < 0) return "a cell array with a dangling reference: the file is corrupt";
    const bool dataset = H5Iget_type(element) == H5I_DATASET;
    const std::string cls = H5ClassAttribute(element);
    const bool empty = H5Aexists(element, "MATLAB_empty") > 0;
    H5Oclose(element);
    if (!dataset || (cls != "char" && !empty)) {
      return "a cell array whose element " + std::to_string(i + 1) + " is " +
             (cls.empty() ? std::string("not a string") : "a " + cls + ", not a string") +
             " (FlexDyn reads cells of strings only)";
    }
  }
  return std::nullopt;
}

herr_t H5VisitTopLevel(hid_t group, const char* name, const H5L_info_t* /*info*/, void* data) {
  ScanResult* result = static_cast<H5ScanData*>(data)->result;
  if (name[0] == '#') return 0;  // #refs#, #subsystem#: reached only through references
  const hid_t object = H5Oopen(group, name, H5P_DEFAULT);
  if (object < 0) {
    result->problems[name] = "cannot be opened: the file is corrupt";
    return 0;
  }
  const H5I_type_t kind = H5Iget_type(object);
  const std::string cls = H5ClassAttribute(object);
  if (kind == H5I_GROUP) {
    result->problems[name] = H5Aexists(object, "MATLAB_sparse") > 0
                                 ? "a sparse matrix (store it with full())"
                                 : "a " + (cls.empty() ? std::string("struct") : cls) +
                                       " (an HDF5 group), which FlexDyn does not read";
  } else if (kind == H5I_DATASET && cls == "cell") {
    if (auto problem = H5CellProblem(object)) result->problems[name] = *problem;
  }
  H5Oclose(object);
  return 0;
}

ScanResult ScanV73(const std::string& path) {
  ScanResult result;
  H5E_auto2_t old_func = nullptr;
  void* old_data = nullptr;
  H5Eget_auto2(H5E_DEFAULT, &old_func, &old_data);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // problems become diagnostics, not stderr dumps
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file < 0) {
    result.file_problem = "not a readable HDF5 (v7.3) MAT-file";
  } else {
    H5ScanData data{&result};
    hsize_t index = 0;
    if (H5Literate(file, H5_INDEX_NAME, H5_ITER_NATIVE, &index, H5VisitTopLevel, &data) < 0)
      result.file_problem = "corrupt v7.3 MAT-file: its variables cannot be listed";
    H5Fclose(file);
  }
  H5Eset_auto2(H5E_DEFAULT, old_func, old_data);
  return result;
}

// ------------------------------------------------------------------ matio helpers
template <typename T>
void ConvertNumbers(const void* data, size_t n, double* out) {
  const T* p = static_cast<const T*>(data);
  for (size_t i = 0; i < n; ++i) out[i] = static_cast<double>(p[i]);
}

bool ToDoubles(const matvar_t* v, size_t n, double* out) {
  switch (v->class_type) {
    case MAT_C_DOUBLE: ConvertNumbers<double>(v->data, n, out); return true;
    case MAT_C_SINGLE: ConvertNumbers<float>(v->data, n, out); return true;
    case MAT_C_INT8: ConvertNumbers<int8_t>(v->data, n, out); return true;
    case MAT_C_UINT8: ConvertNumbers<uint8_t>(v->data, n, out); return true;
    case MAT_C_INT16: ConvertNumbers<int16_t>(v->data, n, out); return true;
    case MAT_C_UINT16: ConvertNumbers<uint16_t>(v->data, n, out); return true;
    case MAT_C_INT32: ConvertNumbers<int32_t>(v->data, n, out); return true;
    case MAT_C_UINT32: ConvertNumbers<uint32_t>(v->data, n, out); return true;
    case MAT_C_INT64: ConvertNumbers<int64_t>(v->data, n, out); return true;
    case MAT_C_UINT64: ConvertNumbers<uint64_t>(v->data, n, out); return true;
    default: return false;
  }
}

// Rows of a char array (column-major storage), trailing blanks and NULs removed.
bool CharRows(const matvar_t* v, std::vector<std::string>* rows, std::string* problem) {
  rows->clear();
  if (v->rank != 2) {
    *problem = "a char array with " + std::to_string(v->rank) + " dimensions";
    return false;
  }
  const size_t r = v->dims[0], c = v->dims[1];
  const size_t numel = r * c;
  if (numel == 0) return true;
  if (v->data == nullptr) {
    *problem = "a char array without data";
    return false;
  }
  std::vector<uint32_t> codes;
  const size_t bytes = v->nbytes;
  switch (v->data_type) {
    case MAT_T_UINT8: case MAT_T_INT8: case MAT_T_UTF8: {
      const unsigned char* p = static_cast<const unsigned char*>(v->data);
      for (size_t i = 0; i < bytes; ++i) codes.push_back(p[i]);
      break;
    }
    case MAT_T_UINT16: case MAT_T_INT16: case MAT_T_UTF16: {
      const uint16_t* p = static_cast<const uint16_t*>(v->data);
      for (size_t i = 0; i < bytes / 2; ++i) codes.push_back(p[i]);
      break;
    }
    case MAT_T_UINT32: case MAT_T_INT32: case MAT_T_UTF32: {
      const uint32_t* p = static_cast<const uint32_t*>(v->data);
      for (size_t i = 0; i < bytes / 4; ++i) codes.push_back(p[i]);
      break;
    }
    default:
      *problem = "a char array of unknown encoding";
      return false;
  }
  auto glyph = [](uint32_t code) { return code < 128 ? static_cast<char>(code) : '?'; };
  auto trimmed = [](std::string s) {
    const size_t e = s.find_last_not_of(std::string(" \0", 2));
    return e == std::string::npos ? std::string() : s.substr(0, e + 1);
  };
  if (codes.size() < numel) {  // multi-byte UTF-8: one string
    std::string s;
    for (uint32_t code : codes) s.push_back(glyph(code));
    rows->push_back(trimmed(s));
    return true;
  }
  for (size_t i = 0; i < r; ++i) {
    std::string s;
    for (size_t j = 0; j < c; ++j) s.push_back(glyph(codes[j * r + i]));
    rows->push_back(trimmed(s));
  }
  return true;
}

bool IsNumericClass(matio_classes c) { return c >= MAT_C_DOUBLE && c <= MAT_C_UINT64; }

std::string ClassNote(const matvar_t* v) {
  switch (v->class_type) {
    case MAT_C_SPARSE: return "a sparse matrix (store it with full())";
    case MAT_C_STRUCT: return "a struct";
    case MAT_C_OBJECT: return "an object";
    case MAT_C_FUNCTION: return "a function handle";
    case MAT_C_OPAQUE: return "an opaque object (a MATLAB string, table, ...)";
    case MAT_C_EMPTY: return "an empty array of no class";
    default: return "an array of an unsupported class";
  }
}

}  // namespace

bool ParseMatVersion(const std::string& text, MatVersion* version) {
  if (text == "5" || text == "7" || text == "v5" || text == "v7") {
    *version = MatVersion::kV5;
    return true;
  }
  if (text == "7.3" || text == "v7.3" || text == "73") {
    *version = MatVersion::kV73;
    return true;
  }
  return false;
}

// ------------------------------------------------------------------ reader
struct MatFileReader::Impl {
  mat_t* mat = nullptr;
  ~Impl() {
    if (mat != nullptr) Mat_Close(mat);
  }
};

MatFileReader::MatFileReader() : impl_(std::make_unique<Impl>()) {}
MatFileReader::~MatFileReader() = default;

std::string MatFileReader::FormatName() const {
  if (impl_->mat == nullptr) return "MAT-file";
  switch (Mat_GetVersion(impl_->mat)) {
    case MAT_FT_MAT73: return "v7.3 (HDF5)";
    case MAT_FT_MAT4: return "Level 4";
    default: return "Level 5";
  }
}

bool MatFileReader::Open(const std::string& path, Diagnostics* diagnostics) {
  if (impl_->mat != nullptr) Mat_Close(impl_->mat);
  impl_->mat = nullptr;
  path_ = path;
  names_.clear();
  variables_.clear();
  const SourceLoc loc{path, 0, 0};
  const char* hint = "save it with MATLAB/Octave 'save -v7' (or -v6, -v7.3) or SciPy savemat";
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    diagnostics->Error(loc, "", "cannot open the MAT-file (no such file)");
    return false;
  }
  InstallMatioLog();
  impl_->mat = Mat_Open(path.c_str(), MAT_ACC_RDONLY);
  if (impl_->mat == nullptr) {
    diagnostics->Error(loc, "", "not a MAT-file that matio can open" + MatioSays(), hint);
    return false;
  }
  // matio recurses into containers and trusts declared sizes: scan a Level 5 file first.
  ScanResult scan;
  const mat_ft version = Mat_GetVersion(impl_->mat);
  if (version == MAT_FT_MAT5 || version == MAT_FT_MAT73) {
    scan = version == MAT_FT_MAT5 ? ScanLevel5(path) : ScanV73(path);
    if (!scan.file_problem.empty()) {
      diagnostics->Error(loc, "", scan.file_problem, hint);
      return false;
    }
    // variables that matio must not even list: refuse the file, naming the variable
    for (const auto& [name, problem] : scan.problems) {
      if (problem.find("deep") != std::string::npos || version == MAT_FT_MAT73) {
        const bool noun = problem.rfind("a ", 0) == 0 || problem.rfind("an ", 0) == 0;
        diagnostics->Error(loc, name, "variable '" + name + "' " + (noun ? "is " : "") + problem,
                           "FlexDyn reads real matrices, strings and cell arrays of strings; "
                           "save the other variables in another file");
        return false;
      }
    }
  }
  while (matvar_t* v = Mat_VarReadNextInfo(impl_->mat)) {
    MatVariable var;
    const std::string name = v->name != nullptr ? v->name : "";
    size_t trailing = 1;
    for (int i = 2; i < v->rank; ++i) trailing *= v->dims[i];
    var.rows = v->rank >= 1 ? static_cast<long>(v->dims[0]) : 0;
    var.cols = v->rank >= 2 ? static_cast<long>(v->dims[1]) : 1;
    if (v->rank > 2 && trailing != 1) {
      var.note = "an array with " + std::to_string(v->rank) + " dimensions";
    } else if (v->class_type == MAT_C_CHAR) {
      var.kind = MatVariable::Kind::kChar;
      var.note = "a char array";
    } else if (v->class_type == MAT_C_CELL) {
      var.kind = MatVariable::Kind::kCell;
      var.note = "a cell array";
    } else if (IsNumericClass(v->class_type)) {
      if (v->isComplex) var.note = "a complex matrix";
      else var.kind = MatVariable::Kind::kNumeric;
    } else {
      var.note = ClassNote(v);
    }
    auto problem = scan.problems.find(name);
    if (problem != scan.problems.end()) {
      var.corrupt = true;
      var.note = problem->second;
    }
    Mat_VarFree(v);
    names_.push_back(name);
    variables_.push_back(std::move(var));
  }
  return true;
}

const MatVariable* MatFileReader::Find(const std::string& name) const {
  for (size_t i = 0; i < names_.size(); ++i)
    if (names_[i] == name) return &variables_[i];
  return nullptr;
}

bool MatFileReader::ReadNumeric(const std::string& name, Eigen::MatrixXd* value,
                                Diagnostics* diagnostics) {
  const SourceLoc loc{path_, 0, 0};
  const MatVariable* info = Find(name);
  const std::string what = "variable '" + name + "'";
  if (info == nullptr) {
    diagnostics->Error(loc, name, "the MAT-file has no " + what);
    return false;
  }
  if (info->corrupt) {
    diagnostics->Error(loc, name, what + " " + info->note);
    return false;
  }
  if (info->kind != MatVariable::Kind::kNumeric) {
    diagnostics->Error(loc, name,
                       what + " is " + (info->note.empty() ? "not a numeric matrix" : info->note),
                       "store it as a real full double matrix");
    return false;
  }
  const double entries = static_cast<double>(info->rows) * static_cast<double>(info->cols);
  if (entries > kMaxMatEntries) {
    diagnostics->Error(loc, name, what + " is declared " + Dims(info->rows, info->cols) +
                                      ", more entries than FlexDyn reads (1e9)");
    return false;
  }
  InstallMatioLog();
  matvar_t* v = Mat_VarRead(impl_->mat, name.c_str());
  if (v == nullptr || (entries > 0 && v->data == nullptr)) {
    if (v != nullptr) Mat_VarFree(v);
    diagnostics->Error(loc, name, "cannot read " + what + MatioSays());
    return false;
  }
  const size_t n = static_cast<size_t>(entries);
  if (v->rank < 2 || v->dims[0] != static_cast<size_t>(info->rows) ||
      v->dims[1] != static_cast<size_t>(info->cols) || v->nbytes < n * Mat_SizeOfClass(v->class_type)) {
    Mat_VarFree(v);
    diagnostics->Error(loc, name, what + ": its data do not match its declared size " +
                                      Dims(info->rows, info->cols));
    return false;
  }
  try {
    value->resize(info->rows, info->cols);
  } catch (const std::bad_alloc&) {
    Mat_VarFree(v);
    diagnostics->Error(loc, name, what + " (" + Dims(info->rows, info->cols) + ") does not fit in memory");
    return false;
  }
  const bool ok = n == 0 || ToDoubles(v, n, value->data());
  Mat_VarFree(v);
  if (!ok) {
    diagnostics->Error(loc, name, what + " has an unsupported numeric class");
    return false;
  }
  return true;
}

bool MatFileReader::ReadStrings(const std::string& name, std::vector<std::string>* strings,
                                Diagnostics* diagnostics) {
  const SourceLoc loc{path_, 0, 0};
  const MatVariable* info = Find(name);
  const std::string what = "variable '" + name + "'";
  const char* hint = "store names as a cell array of strings or a char matrix";
  strings->clear();
  if (info == nullptr) {
    diagnostics->Error(loc, name, "the MAT-file has no " + what);
    return false;
  }
  if (info->corrupt || (info->kind != MatVariable::Kind::kChar && info->kind != MatVariable::Kind::kCell)) {
    diagnostics->Error(loc, name,
                       what + " " + (info->corrupt ? info->note : "must be a char matrix or a cell array of strings"),
                       hint);
    return false;
  }
  InstallMatioLog();
  matvar_t* v = Mat_VarRead(impl_->mat, name.c_str());
  if (v == nullptr) {
    diagnostics->Error(loc, name, "cannot read " + what + MatioSays());
    return false;
  }
  std::string problem;
  bool ok = true;
  if (v->class_type == MAT_C_CHAR) {
    ok = CharRows(v, strings, &problem);
  } else {
    const size_t count = v->nbytes / sizeof(matvar_t*);
    size_t numel = 1;
    for (int i = 0; i < v->rank; ++i) numel *= v->dims[i];
    matvar_t** cells = static_cast<matvar_t**>(v->data);
    if (numel > 0 && (cells == nullptr || count < numel)) {
      ok = false;
      problem = "a cell array without its elements";
    }
    for (size_t i = 0; ok && i < numel; ++i) {
      const matvar_t* cell = cells[i];
      std::vector<std::string> rows;
      if (cell == nullptr || cell->class_type != MAT_C_CHAR) {
        ok = false;
        problem = "a cell array whose element " + std::to_string(i + 1) + " is not a string";
      } else if (!CharRows(cell, &rows, &problem)) {
        ok = false;
      } else if (rows.size() > 1) {
        ok = false;
        problem = "a cell array whose element " + std::to_string(i + 1) + " is a char matrix of " +
                  std::to_string(rows.size()) + " rows";
      } else {
        strings->push_back(rows.empty() ? "" : rows.front());
      }
    }
  }
  Mat_VarFree(v);
  if (!ok) {
    strings->clear();
    diagnostics->Error(loc, name, what + " is " + problem, hint);
  }
  return ok;
}

bool ReadMatFile(const std::string& path, std::map<std::string, MatVariable>* variables,
                 Diagnostics* diagnostics) {
  variables->clear();
  MatFileReader reader;
  if (!reader.Open(path, diagnostics)) return false;
  bool ok = true;
  for (size_t i = 0; i < reader.names().size(); ++i) {
    const std::string& name = reader.names()[i];
    MatVariable var = reader.variables()[i];
    if (!var.corrupt && var.kind == MatVariable::Kind::kNumeric) {
      ok = reader.ReadNumeric(name, &var.value, diagnostics) && ok;
    } else if (!var.corrupt &&
               (var.kind == MatVariable::Kind::kChar || var.kind == MatVariable::Kind::kCell)) {
      Diagnostics quiet;  // a cell of non-strings is listed as kOther, not an error
      if (!reader.ReadStrings(name, &var.strings, &quiet)) {
        var.kind = MatVariable::Kind::kOther;
        var.note = quiet.items().empty() ? "unreadable" : quiet.items().front().message;
      }
    }
    (*variables)[name] = std::move(var);
  }
  return ok;
}

// ------------------------------------------------------------------ writer
struct MatFileWriter::Impl {
  std::string path, temp;
  MatVersion version;
  mat_t* mat = nullptr;
  bool committed = false;
};

MatFileWriter::MatFileWriter(const std::string& path, MatVersion version)
    : impl_(std::make_unique<Impl>()) {
  impl_->path = path;
  impl_->version = version;
  // a temporary in the same directory, so the final rename stays on one file system
  impl_->temp = path + ".tmp-" + std::to_string(::getpid());
}

MatFileWriter::~MatFileWriter() {
  if (impl_->mat != nullptr) Mat_Close(impl_->mat);
  if (!impl_->committed) {
    std::error_code ec;
    std::filesystem::remove(impl_->temp, ec);
  }
}

bool MatFileWriter::Open(std::string* error) {
  InstallMatioLog();
  std::error_code ec;
  std::filesystem::remove(impl_->temp, ec);
  const mat_ft ft = impl_->version == MatVersion::kV73 ? MAT_FT_MAT73 : MAT_FT_MAT5;
  // the descriptive text MATLAB writes, so that `file` and MATLAB's own checks recognize it
  const char* header = impl_->version == MatVersion::kV73
                           ? "MATLAB 7.3 MAT-file, Platform: FlexDyn, Created by: FlexDyn HDF5 schema 1.00 ."
                           : "MATLAB 5.0 MAT-file, Platform: FlexDyn, Created by: FlexDyn";
  impl_->mat = Mat_CreateVer(impl_->temp.c_str(), header, ft);
  if (impl_->mat == nullptr) {
    *error = "cannot write '" + impl_->path + "' (cannot create '" + impl_->temp + "')" + MatioSays();
    return false;
  }
  return true;
}

namespace {
bool WriteVariable(mat_t* mat, matvar_t* v, const std::string& path, const std::string& name,
                   std::string* error) {
  if (v == nullptr) {
    *error = "cannot write '" + path + "': variable '" + name + "': matio cannot create it" + MatioSays();
    return false;
  }
  const int rc = Mat_VarWrite(mat, v, MAT_COMPRESSION_ZLIB);
  Mat_VarFree(v);
  if (rc != 0) {
    *error = "cannot write '" + path + "': variable '" + name + "'" + MatioSays();
    return false;
  }
  return true;
}

// `copy`: the variable gets its own copy of the characters (cell elements, freed with the cell);
// otherwise it points into *storage.
matvar_t* CreateCharMatrix(const char* name, const std::vector<std::string>& rows,
                           std::vector<uint16_t>* storage, bool copy) {
  size_t width = 0;
  for (const std::string& s : rows) width = std::max(width, s.size());
  const size_t nrows = width == 0 ? 0 : rows.size();
  storage->assign(nrows * width, ' ');
  for (size_t c = 0; c < width; ++c)
    for (size_t r = 0; r < nrows; ++r)
      if (c < rows[r].size()) (*storage)[c * nrows + r] = static_cast<unsigned char>(rows[r][c]);
  size_t dims[2] = {nrows, width};
  return Mat_VarCreate(name, MAT_C_CHAR, MAT_T_UINT16, 2, dims,
                       storage->empty() ? nullptr : storage->data(), copy ? 0 : MAT_F_DONT_COPY_DATA);
}
}  // namespace

bool MatFileWriter::WriteNumeric(const std::string& name, const Eigen::MatrixXd& value,
                                 std::string* error) {
  size_t dims[2] = {static_cast<size_t>(value.rows()), static_cast<size_t>(value.cols())};
  // matio only reads the data; Eigen's storage is column-major like MATLAB's
  matvar_t* v = Mat_VarCreate(name.c_str(), MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims,
                              value.size() == 0 ? nullptr : const_cast<double*>(value.data()),
                              MAT_F_DONT_COPY_DATA);
  return WriteVariable(impl_->mat, v, impl_->path, name, error);
}

bool MatFileWriter::WriteCharMatrix(const std::string& name, const std::vector<std::string>& rows,
                                    std::string* error) {
  std::vector<uint16_t> storage;
  return WriteVariable(impl_->mat, CreateCharMatrix(name.c_str(), rows, &storage, false), impl_->path,
                       name, error);
}

bool MatFileWriter::WriteCellStrings(const std::string& name, const std::vector<std::string>& strings,
                                     std::string* error) {
  size_t dims[2] = {1, strings.size()};
  matvar_t* cell = Mat_VarCreate(name.c_str(), MAT_C_CELL, MAT_T_CELL, 2, dims, nullptr, 0);
  if (cell == nullptr) return WriteVariable(impl_->mat, nullptr, impl_->path, name, error);
  // each element owns a copy of its characters (Mat_VarFree of the cell frees the elements)
  for (size_t i = 0; i < strings.size(); ++i) {
    std::vector<uint16_t> storage;
    matvar_t* element = CreateCharMatrix(nullptr, {strings[i]}, &storage, true);
    if (element == nullptr) {
      Mat_VarFree(cell);
      return WriteVariable(impl_->mat, nullptr, impl_->path, name, error);
    }
    Mat_VarSetCell(cell, static_cast<int>(i), element);
  }
  return WriteVariable(impl_->mat, cell, impl_->path, name, error);
}

bool MatFileWriter::Commit(std::string* error) {
  if (impl_->mat == nullptr) {
    *error = "cannot write '" + impl_->path + "': the file is not open";
    return false;
  }
  const int rc = Mat_Close(impl_->mat);
  impl_->mat = nullptr;
  if (rc != 0) {
    *error = "error writing '" + impl_->temp + "'" + MatioSays();
    return false;
  }
  std::error_code ec;
  std::filesystem::rename(impl_->temp, impl_->path, ec);
  if (ec) {
    *error = "cannot write '" + impl_->path + "': " + ec.message();
    return false;
  }
  impl_->committed = true;
  return true;
}

}  // namespace flexdyn::io
