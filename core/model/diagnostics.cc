#include "core/model/diagnostics.h"

#include <algorithm>
#include <cctype>
#include <sstream>

namespace flexdyn {

void Diagnostics::Add(Severity severity, const SourceLoc& loc, const std::string& field,
                      const std::string& message, const std::string& hint) {
  items_.push_back(Diagnostic{severity, loc, field, message, hint});
}

bool Diagnostics::has_errors() const { return num_errors() > 0; }

int Diagnostics::num_errors() const {
  int n = 0;
  for (const Diagnostic& d : items_) n += d.severity == Severity::kError ? 1 : 0;
  return n;
}

int Diagnostics::num_warnings() const {
  int n = 0;
  for (const Diagnostic& d : items_) n += d.severity == Severity::kWarning ? 1 : 0;
  return n;
}

void Diagnostics::Append(const Diagnostics& other) {
  items_.insert(items_.end(), other.items_.begin(), other.items_.end());
}

std::string Diagnostics::Format(const Diagnostic& d) {
  std::ostringstream out;
  out << (d.loc.file.empty() ? std::string("<model>") : d.loc.file);
  if (d.loc.line > 0) out << ':' << d.loc.line << ':' << d.loc.column;
  switch (d.severity) {
    case Severity::kError: out << ": error: "; break;
    case Severity::kWarning: out << ": warning: "; break;
    case Severity::kNote: out << ": note: "; break;
  }
  if (!d.field.empty()) out << d.field << ": ";
  out << d.message;
  if (!d.hint.empty()) out << " (" << d.hint << ")";
  return out.str();
}

std::string Diagnostics::FormatAll() const {
  std::string all;
  for (const Diagnostic& d : items_) all += Format(d) + "\n";
  return all;
}

std::string Quote(const std::string& s) {
  const std::string shown = s.size() > 40 ? s.substr(0, 37) + "..." : s;
  return "'" + shown + "'";
}

std::string ListWords(const std::vector<std::string>& words) {
  std::string all;
  for (const std::string& w : words) all += (all.empty() ? "" : ", ") + w;
  return all;
}

int EditDistance(const std::string& a, const std::string& b) {
  std::vector<int> previous(b.size() + 1), current(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) previous[j] = static_cast<int>(j);
  for (size_t i = 1; i <= a.size(); ++i) {
    current[0] = static_cast<int>(i);
    for (size_t j = 1; j <= b.size(); ++j) {
      const int substitution = previous[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      current[j] = std::min({previous[j] + 1, current[j - 1] + 1, substitution});
    }
    std::swap(previous, current);
  }
  return previous[b.size()];
}

std::string ClosestMatch(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  int best_distance = 1 << 30;
  for (const std::string& c : candidates) {
    const int d = EditDistance(word, c);
    if (d < best_distance) {
      best_distance = d;
      best = c;
    }
  }
  const int limit = std::max(2, static_cast<int>(word.size()) / 3);
  if (best_distance <= limit) return best;
  size_t best_prefix = 0;
  bool unique = false;
  for (const std::string& c : candidates) {
    size_t k = 0;
    while (k < word.size() && k < c.size() && word[k] == c[k]) ++k;
    if (k > best_prefix) {
      best_prefix = k;
      best = c;
      unique = true;
    } else if (k == best_prefix) {
      unique = false;
    }
  }
  return best_prefix >= 3 && unique ? best : "";
}

std::string MessageNumber(double x) {
  std::ostringstream out;
  out.precision(10);
  out << x;
  return out.str();
}

bool IsValidName(const std::string& name) {
  if (name.empty()) return false;
  const unsigned char first = static_cast<unsigned char>(name[0]);
  if (!(std::isalpha(first) || first == '_')) return false;
  for (char c : name) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (!(std::isalnum(u) || c == '_' || c == '-')) return false;
  }
  return true;
}

}  // namespace flexdyn
