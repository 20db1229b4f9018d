// ARFF reader (a small tokenizer that tracks line and column) and writer.
#include "learners/arff.h"

#include <cctype>
#include <charconv>
#include <cstdlib>
#include <fstream>
#include <ostream>
#include <sstream>

#include <fmt/format.h>

#include "learners/internal/weka_text.h"

namespace autoexp::learners {

ArffError::ArffError(std::string source, int line, int column, const std::string& message)
    : std::runtime_error(fmt::format("{}:{}:{}: {}", source, line, column, message)),
      source_(std::move(source)),
      line_(line),
      column_(column) {}

namespace {

// One token of an ARFF line.
struct Token {
  enum class Kind { kWord, kQuoted, kComma, kOpenBrace, kCloseBrace, kEnd };
  Kind kind = Kind::kEnd;
  std::string text;
  int column = 0;  // 1-based
};

// Splits one line into tokens the way Weka's StreamTokenizer does: blanks separate, ',' '{'
// '}' stand alone, quotes (' or ") enclose text with backslash escapes, '%' starts a comment.
class LineLexer {
 public:
  LineLexer(const std::string& line, int line_number, const std::string& source)
      : line_(line), line_number_(line_number), source_(source) {}

  Token next() {
    while (pos_ < line_.size() && static_cast<unsigned char>(line_[pos_]) <= ' ') ++pos_;
    Token t;
    t.column = static_cast<int>(pos_) + 1;
    if (pos_ >= line_.size() || line_[pos_] == '%') {
      t.kind = Token::Kind::kEnd;
      return t;
    }
    const char c = line_[pos_];
    if (c == ',') {
      ++pos_;
      t.kind = Token::Kind::kComma;
      return t;
    }
    if (c == '{') {
      ++pos_;
      t.kind = Token::Kind::kOpenBrace;
      return t;
    }
    if (c == '}') {
      ++pos_;
      t.kind = Token::Kind::kCloseBrace;
      return t;
    }
    if (c == '\'' || c == '"') {
      t.kind = Token::Kind::kQuoted;
      ++pos_;
      while (true) {
        if (pos_ >= line_.size()) {
          throw ArffError(source_, line_number_, t.column,
                          fmt::format("unterminated quoted string (missing {})", c));
        }
        char d = line_[pos_++];
        if (d == c) break;
        if (d == '\\' && pos_ < line_.size()) {
          char e = line_[pos_++];
          switch (e) {
            case 'n':
              t.text += '\n';
              break;
            case 't':
              t.text += '\t';
              break;
            case 'r':
              t.text += '\r';
              break;
            case 'u':
              if (line_.compare(pos_, 4, "001E") == 0) {
                t.text += '\x1e';
                pos_ += 4;
              } else {
                t.text += "\\u";
              }
              break;
            default:
              t.text += e;  // \' \" \\ \%
          }
        } else {
          t.text += d;
        }
      }
      return t;
    }
    t.kind = Token::Kind::kWord;
    while (pos_ < line_.size()) {
      const char d = line_[pos_];
      if (static_cast<unsigned char>(d) <= ' ' || d == ',' || d == '{' || d == '}' || d == '%' ||
          d == '\'' || d == '"') {
        break;
      }
      t.text += d;
      ++pos_;
    }
    return t;
  }

  // The rest of the line after the current position (for messages).
  int column() const { return static_cast<int>(pos_) + 1; }

 private:
  const std::string& line_;
  std::size_t pos_ = 0;
  int line_number_;
  const std::string& source_;
};

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool is_name_token(const Token& t) {
  return t.kind == Token::Kind::kWord || t.kind == Token::Kind::kQuoted;
}

// Parses a number the way Java's Double.valueOf would accept it (decimal forms).
bool parse_number(const std::string& text, double& out) {
  if (text.empty()) return false;
  const char* begin = text.c_str();
  if (*begin == '+') ++begin;
  char* end = nullptr;
  out = std::strtod(begin, &end);
  if (end != text.c_str() + text.size()) return false;
  // strtod accepts "nan", "inf", hex: Weka's numbers are decimal.
  for (const char* p = begin; p != end; ++p) {
    if (!(std::isdigit(static_cast<unsigned char>(*p)) || *p == '.' || *p == 'e' || *p == 'E' ||
          *p == '-' || *p == '+')) {
      return false;
    }
  }
  return true;
}

class ArffParser {
 public:
  ArffParser(const std::string& text, const std::string& source) : source_(source) {
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      lines_.push_back(line);
    }
  }

  Dataset parse() {
    parse_header();
    Dataset data(relation_, attributes_);
    parse_data(data);
    return data;
  }

 private:
  [[noreturn]] void fail(int line, int column, const std::string& message) const {
    throw ArffError(source_, line, column, message);
  }

  void parse_header() {
    bool have_relation = false;
    for (; current_ < lines_.size(); ++current_) {
      const int line_number = static_cast<int>(current_) + 1;
      LineLexer lexer(lines_[current_], line_number, source_);
      Token keyword = lexer.next();
      if (keyword.kind == Token::Kind::kEnd) continue;
      if (keyword.kind != Token::Kind::kWord || keyword.text.empty() || keyword.text[0] != '@') {
        fail(line_number, keyword.column,
             have_relation ? "expected @attribute or @data" : "expected @relation");
      }
      const std::string kw = lower(keyword.text);
      if (kw == "@relation") {
        if (have_relation) fail(line_number, keyword.column, "a second @relation");
        Token name = lexer.next();
        if (!is_name_token(name)) fail(line_number, name.column, "expected the relation's name");
        relation_ = name.text;
        have_relation = true;
        expect_end(lexer, line_number);
      } else if (kw == "@attribute") {
        if (!have_relation) fail(line_number, keyword.column, "@attribute before @relation");
        parse_attribute(lexer, line_number);
      } else if (kw == "@data") {
        if (!have_relation) fail(line_number, keyword.column, "@data before @relation");
        if (attributes_.empty()) fail(line_number, keyword.column, "@data without any @attribute");
        expect_end(lexer, line_number);
        ++current_;
        return;
      } else {
        fail(line_number, keyword.column,
             fmt::format("unknown keyword '{}' (expected @relation, @attribute or @data)",
                         keyword.text));
      }
    }
    fail(static_cast<int>(lines_.size()) + 1, 1, "premature end of file: no @data section");
  }

  void expect_end(LineLexer& lexer, int line_number) {
    Token t = lexer.next();
    if (t.kind != Token::Kind::kEnd) fail(line_number, t.column, "unexpected text at end of line");
  }

  void parse_attribute(LineLexer& lexer, int line_number) {
    Token name = lexer.next();
    if (!is_name_token(name)) fail(line_number, name.column, "expected the attribute's name");
    for (const auto& a : attributes_) {
      if (a.name == name.text) {
        fail(line_number, name.column, fmt::format("attribute '{}' declared twice", name.text));
      }
    }
    Token type = lexer.next();
    if (type.kind == Token::Kind::kOpenBrace) {
      std::vector<std::string> labels;
      while (true) {
        Token label = lexer.next();
        if (label.kind == Token::Kind::kCloseBrace && labels.empty()) break;
        if (!is_name_token(label)) {
          fail(line_number, label.column, "expected a nominal label inside {…}");
        }
        for (const auto& l : labels) {
          if (l == label.text) {
            fail(
                line_number, label.column,
                fmt::format("label '{}' declared twice for attribute '{}'", label.text, name.text));
          }
        }
        labels.push_back(label.text);
        Token sep = lexer.next();
        if (sep.kind == Token::Kind::kCloseBrace) break;
        if (sep.kind != Token::Kind::kComma) {
          fail(line_number, sep.column, "expected ',' or '}' in the nominal list");
        }
      }
      attributes_.push_back(Attribute::nominal(name.text, std::move(labels)));
    } else if (type.kind == Token::Kind::kWord) {
      const std::string t = lower(type.text);
      if (t == "numeric" || t == "real" || t == "integer") {
        attributes_.push_back(Attribute::numeric(name.text));
      } else if (t == "string" || t == "date" || t == "relational") {
        fail(line_number, type.column,
             fmt::format("attribute '{}': {} attributes are not supported (use numeric or "
                         "nominal)",
                         name.text, t));
      } else {
        fail(line_number, type.column,
             fmt::format("attribute '{}': unknown type '{}' (expected numeric, real, integer or "
                         "{{…}})",
                         name.text, type.text));
      }
    } else {
      fail(line_number, type.column, fmt::format("attribute '{}': expected a type", name.text));
    }
    expect_end(lexer, line_number);
  }

  double convert(const Token& t, int attribute, int line_number) {
    const Attribute& attr = attributes_[attribute];
    if (t.kind == Token::Kind::kWord && t.text == "?") return kMissing;
    if (attr.is_nominal()) {
      const int index = attr.index_of(t.text);
      if (index < 0) {
        fail(line_number, t.column,
             fmt::format("'{}' is not a label of nominal attribute '{}'", t.text, attr.name));
      }
      return index;
    }
    double v = 0;
    if (t.kind != Token::Kind::kWord || !parse_number(t.text, v)) {
      fail(
          line_number, t.column,
          fmt::format("expected a number for numeric attribute '{}', got '{}'", attr.name, t.text));
    }
    return v;
  }

  // Parses an optional "{weight}" at the end of a row.
  double parse_weight(LineLexer& lexer, Token t, int line_number) {
    if (t.kind == Token::Kind::kEnd) return 1.0;
    if (t.kind != Token::Kind::kOpenBrace) {
      fail(line_number, t.column, "unexpected text after the last value");
    }
    Token w = lexer.next();
    double weight = 0;
    if (w.kind != Token::Kind::kWord || !parse_number(w.text, weight) || weight < 0) {
      fail(line_number, w.column, "expected a non-negative instance weight inside {…}");
    }
    Token close = lexer.next();
    if (close.kind != Token::Kind::kCloseBrace) fail(line_number, close.column, "expected '}'");
    expect_end(lexer, line_number);
    return weight;
  }

  void parse_data(Dataset& data) {
    const int n = static_cast<int>(attributes_.size());
    std::vector<double> values(attributes_.size());
    for (; current_ < lines_.size(); ++current_) {
      const int line_number = static_cast<int>(current_) + 1;
      LineLexer lexer(lines_[current_], line_number, source_);
      Token t = lexer.next();
      if (t.kind == Token::Kind::kEnd) continue;
      double weight = 1.0;
      if (t.kind == Token::Kind::kOpenBrace) {
        // Sparse row: {index value, ...}; absent values are 0 (Weka's convention).
        std::fill(values.begin(), values.end(), 0.0);
        int last_index = -1;
        t = lexer.next();
        while (t.kind != Token::Kind::kCloseBrace) {
          int index = -1;
          if (t.kind != Token::Kind::kWord ||
              std::from_chars(t.text.data(), t.text.data() + t.text.size(), index).ec !=
                  std::errc() ||
              index < 0 || index >= n) {
            fail(line_number, t.column,
                 fmt::format("expected an attribute index 0..{} in the sparse row", n - 1));
          }
          if (index <= last_index) {
            fail(line_number, t.column, "sparse indices must increase");
          }
          last_index = index;
          Token v = lexer.next();
          if (!is_name_token(v)) fail(line_number, v.column, "expected a value after the index");
          values[index] = convert(v, index, line_number);
          t = lexer.next();
          if (t.kind == Token::Kind::kComma) {
            t = lexer.next();
          } else if (t.kind != Token::Kind::kCloseBrace) {
            fail(line_number, t.column, "expected ',' or '}' in the sparse row");
          }
        }
        // Sparse zero for a nominal attribute means its first label.
        weight = parse_weight(lexer, lexer.next(), line_number);
      } else {
        for (int a = 0; a < n; ++a) {
          if (a > 0) {
            if (t.kind != Token::Kind::kComma) {
              fail(line_number, t.column,
                   t.kind == Token::Kind::kEnd
                       ? fmt::format("premature end of line: {} values, expected {}", a, n)
                       : "expected ','");
            }
            t = lexer.next();
          }
          if (!is_name_token(t)) {
            fail(line_number, t.column,
                 fmt::format("expected a value for attribute '{}'", attributes_[a].name));
          }
          values[a] = convert(t, a, line_number);
          t = lexer.next();
        }
        if (t.kind == Token::Kind::kComma) {
          Token after = lexer.next();
          if (after.kind != Token::Kind::kOpenBrace) {
            fail(line_number, after.column, fmt::format("too many values: expected {}", n));
          }
          t = after;
        }
        weight = parse_weight(lexer, t, line_number);
      }
      data.add_row(values, weight);
    }
  }

  std::string source_;
  std::vector<std::string> lines_;
  std::size_t current_ = 0;
  std::string relation_;
  std::vector<Attribute> attributes_;
};

// A number that reads back to the same double, without a needless ".0".
std::string number_text(double v) {
  char buffer[64];
  auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, result.ptr);
}

}  // namespace

Dataset parse_arff(const std::string& text, const std::string& source) {
  return ArffParser(text, source).parse();
}

Dataset read_arff_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ArffError(path, 0, 0, "cannot open the file");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return parse_arff(buffer.str(), path);
}

void write_arff(const Dataset& data, std::ostream& out) {
  out << "@relation " << internal::weka_quote(data.relation()) << "\n\n";
  for (int a = 0; a < data.num_attributes(); ++a) {
    const Attribute& attr = data.attribute(a);
    out << "@attribute " << internal::weka_quote(attr.name) << ' ';
    if (attr.is_numeric()) {
      out << "numeric\n";
    } else {
      out << '{';
      for (int v = 0; v < attr.num_values(); ++v) {
        if (v > 0) out << ',';
        out << internal::weka_quote(attr.values[v]);
      }
      out << "}\n";
    }
  }
  out << "\n@data\n";
  for (std::size_t r = 0; r < data.num_rows(); ++r) {
    for (int a = 0; a < data.num_attributes(); ++a) {
      if (a > 0) out << ',';
      const double v = data.value(r, a);
      if (is_missing(v)) {
        out << '?';
      } else if (data.attribute(a).is_nominal()) {
        out << internal::weka_quote(data.attribute(a).values[static_cast<std::size_t>(v)]);
      } else {
        out << number_text(v);
      }
    }
    if (data.weight(r) != 1.0) out << ", {" << number_text(data.weight(r)) << '}';
    out << '\n';
  }
}

void write_arff_file(const Dataset& data, const std::string& path) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error(fmt::format("{}: cannot write the file", path));
  write_arff(data, out);
  if (!out) throw std::runtime_error(fmt::format("{}: write failed", path));
}

}  // namespace autoexp::learners
