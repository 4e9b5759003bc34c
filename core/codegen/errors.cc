#include "core/codegen/errors.h"

#include <algorithm>

#include "absl/strings/str_format.h"

namespace ltlcg::codegen {
namespace {

std::string Format(std::string_view kind, int line, std::string_view message,
                   std::string_view hint) {
  std::string out = Cat(kind, ": ", message);
  if (line > 0) Append(&out, " (line ", line, ")");
  if (!hint.empty()) Append(&out, "; ", hint);
  return out;
}

std::size_t EditDistance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

}  // namespace

absl::Status PyError(std::string_view kind, int line, std::string_view message,
                     std::string_view hint) {
  return absl::InvalidArgumentError(Format(kind, line, message, hint));
}

absl::Status LimitError(std::string_view kind, int line, std::string_view message) {
  return absl::ResourceExhaustedError(Format(kind, line, message, {}));
}

std::string ClosestName(std::string_view name, const std::vector<std::string>& candidates) {
  if (name.size() > 64) return "";
  std::string best;
  std::size_t best_distance = 3;
  for (const std::string& c : candidates) {
    if (c == name || c.size() > name.size() + 2 || c.size() + 2 < name.size()) continue;
    std::size_t d = EditDistance(name, c);
    if (d < best_distance && 3 * d < std::max(name.size(), c.size())) {
      best = c;
      best_distance = d;
    }
  }
  return best;
}

std::string QuoteForMessage(std::string_view s, std::size_t max_chars) {
  std::string out = "'";
  std::size_t n = 0;
  for (unsigned char c : s) {
    if (n++ == max_chars) {
      out += "...";
      break;
    }
    if (c == '\'' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c < 0x20 || c == 0x7f) {
      out += absl::StrFormat("\\x%02x", c);
    } else {
      out += static_cast<char>(c);
    }
  }
  out += "'";
  return out;
}

}  // namespace ltlcg::codegen
