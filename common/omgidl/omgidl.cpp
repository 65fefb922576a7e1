#include "omgidl/omgidl.hpp"

#include <cctype>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <functional>

namespace usv::omgidl {

// ---------------------------------------------------------------------------------------------
// Parsing
// ---------------------------------------------------------------------------------------------

namespace {

struct Token {
  std::string text;
  int line = 0;
};

/// Splits IDL text into identifiers (with "::" kept as its own token), numbers and
/// punctuation; drops comments and preprocessor lines.
std::vector<Token> tokenize(const std::string& text) {
  std::vector<Token> tokens;
  int line = 1;
  std::size_t i = 0;
  bool line_start = true;
  while (i < text.size()) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      ++i;
      line_start = true;
      continue;
    }
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
      continue;
    }
    if (line_start && c == '#') {  // preprocessor line (includes are inlined already)
      while (i < text.size() && text[i] != '\n') ++i;
      continue;
    }
    line_start = false;
    if (c == '/' && i + 1 < text.size() && text[i + 1] == '/') {
      while (i < text.size() && text[i] != '\n') ++i;
      continue;
    }
    if (c == '/' && i + 1 < text.size() && text[i + 1] == '*') {
      i += 2;
      while (i + 1 < text.size() && !(text[i] == '*' && text[i + 1] == '/')) {
        if (text[i] == '\n') ++line;
        ++i;
      }
      i += 2;
      continue;
    }
    if (std::isalnum(static_cast<unsigned char>(c)) || c == '_') {
      std::size_t j = i;
      while (j < text.size() &&
             (std::isalnum(static_cast<unsigned char>(text[j])) || text[j] == '_')) {
        ++j;
      }
      tokens.push_back({text.substr(i, j - i), line});
      i = j;
      continue;
    }
    if (c == ':' && i + 1 < text.size() && text[i + 1] == ':') {
      tokens.push_back({"::", line});
      i += 2;
      continue;
    }
    if (c == '"') {  // string literal (annotation arguments): kept whole
      std::size_t j = i + 1;
      while (j < text.size() && text[j] != '"') ++j;
      tokens.push_back({text.substr(i, j + 1 - i), line});
      i = j + 1;
      continue;
    }
    tokens.push_back({std::string(1, c), line});
    ++i;
  }
  return tokens;
}

}  // namespace

class Parser {
 public:
  explicit Parser(const std::string& text) : tokens_(tokenize(text)) {}

  Schema run() {
    definitions(/*until_brace=*/false);
    return std::move(schema_);
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    const int line =
        pos_ < tokens_.size() ? tokens_[pos_].line : (tokens_.empty() ? 1 : tokens_.back().line);
    throw Error("IDL line " + std::to_string(line) + ": " + what);
  }
  bool at_end() const { return pos_ >= tokens_.size(); }
  const std::string& peek(std::size_t ahead = 0) const {
    static const std::string kEnd;
    return pos_ + ahead < tokens_.size() ? tokens_[pos_ + ahead].text : kEnd;
  }
  std::string next() {
    if (at_end()) fail("unexpected end of the schema");
    return tokens_[pos_++].text;
  }
  void expect(const std::string& text) {
    if (peek() != text) fail("expected '" + text + "', found '" + peek() + "'");
    ++pos_;
  }
  bool accept(const std::string& text) {
    if (peek() != text) return false;
    ++pos_;
    return true;
  }
  std::string identifier() {
    const std::string t = next();
    if (t.empty() || !(std::isalpha(static_cast<unsigned char>(t[0])) || t[0] == '_')) {
      --pos_;
      fail("expected a name, found '" + t + "'");
    }
    return t;
  }
  std::uint32_t number() {
    const std::string t = next();
    std::uint32_t value = 0;
    const auto result = std::from_chars(t.data(), t.data() + t.size(), value);
    if (result.ec != std::errc() || result.ptr != t.data() + t.size()) {
      --pos_;
      fail("expected a positive integer, found '" + t + "'");
    }
    return value;
  }

  /// Skips annotations; returns whether @key was among them.
  bool annotations() {
    bool key = false;
    while (accept("@")) {
      std::string name = identifier();
      while (accept("::")) name = identifier();
      if (name == "key") key = true;
      if (accept("(")) {
        int depth = 1;
        while (depth > 0) {
          const std::string t = next();
          if (t == "(") ++depth;
          if (t == ")") --depth;
        }
        if (name == "key" && tokens_[pos_ - 2].text == "FALSE") key = false;
      }
    }
    return key;
  }

  std::string scoped(const std::string& name) const {
    std::string out;
    for (const std::string& s : scope_) out += s + "::";
    return out + name;
  }

  void definitions(bool until_brace) {
    while (!at_end()) {
      if (until_brace && peek() == "}") return;
      annotations();
      const std::string keyword = next();
      if (keyword == ";") continue;
      if (keyword == "module") {
        scope_.push_back(identifier());
        expect("{");
        definitions(true);
        expect("}");
        accept(";");
        scope_.pop_back();
      } else if (keyword == "struct") {
        structure();
      } else if (keyword == "enum") {
        enumeration();
      } else if (keyword == "typedef") {
        Type type = type_spec();
        const std::string name = identifier();
        type = array_suffix(type);
        expect(";");
        aliases_[scoped(name)] = type;
      } else {
        --pos_;
        fail("unsupported IDL construct '" + keyword + "'");
      }
    }
    if (until_brace) fail("missing '}'");
  }

  void structure() {
    Struct s;
    s.name = scoped(identifier());
    if (accept(";")) return;  // forward declaration
    if (accept(":")) fail("struct inheritance is not supported");
    expect("{");
    while (!accept("}")) {
      const bool key = annotations();
      const Type type = type_spec();
      do {
        Member m;
        m.key = key;
        m.name = identifier();
        m.type = array_suffix(type);
        s.members.push_back(std::move(m));
      } while (accept(","));
      expect(";");
    }
    accept(";");
    schema_.structs_[s.name] = std::move(s);
  }

  void enumeration() {
    Enum e;
    e.name = scoped(identifier());
    expect("{");
    do {
      annotations();
      if (peek() == "}") break;
      e.enumerators.push_back(identifier());
    } while (accept(","));
    expect("}");
    accept(";");
    // Enumerators live in the enclosing scope (IDL): keep the enum by its scoped name only.
    schema_.enums_[e.name] = std::move(e);
  }

  Type array_suffix(Type element) {
    std::vector<std::uint32_t> dims;
    while (accept("[")) {
      dims.push_back(number());
      expect("]");
    }
    for (auto it = dims.rbegin(); it != dims.rend(); ++it) {
      Type array;
      array.kind = Kind::kArray;
      array.bound = *it;
      array.element = std::make_shared<Type>(element);
      element = array;
    }
    return element;
  }

  Type primitive(Kind kind) {
    Type t;
    t.kind = kind;
    return t;
  }

  Type type_spec() {
    const std::string t = next();
    if (t == "sequence") {
      expect("<");
      Type seq;
      seq.kind = Kind::kSequence;
      seq.element = std::make_shared<Type>(type_spec());
      if (accept(",")) seq.bound = number();
      expect(">");
      return seq;
    }
    if (t == "string") {
      Type s = primitive(Kind::kString);
      if (accept("<")) {
        s.bound = number();
        expect(">");
      }
      return s;
    }
    if (t == "boolean") return primitive(Kind::kBool);
    if (t == "octet") return primitive(Kind::kOctet);
    if (t == "char") return primitive(Kind::kChar);
    if (t == "int8") return primitive(Kind::kInt8);
    if (t == "uint8") return primitive(Kind::kUInt8);
    if (t == "int16" || t == "short") return primitive(Kind::kInt16);
    if (t == "uint16") return primitive(Kind::kUInt16);
    if (t == "int32") return primitive(Kind::kInt32);
    if (t == "uint32") return primitive(Kind::kUInt32);
    if (t == "int64") return primitive(Kind::kInt64);
    if (t == "uint64") return primitive(Kind::kUInt64);
    if (t == "float") return primitive(Kind::kFloat);
    if (t == "double") return primitive(Kind::kDouble);
    if (t == "long") {
      if (accept("long")) return primitive(Kind::kInt64);
      if (peek() == "double") fail("long double is not supported");
      return primitive(Kind::kInt32);
    }
    if (t == "unsigned") {
      const std::string w = next();
      if (w == "short") return primitive(Kind::kUInt16);
      if (w == "long") return accept("long") ? primitive(Kind::kUInt64) : primitive(Kind::kUInt32);
      --pos_;
      fail("unsupported type 'unsigned " + w + "'");
    }
    if (t == "wchar" || t == "wstring" || t == "any" || t == "fixed" || t == "map") {
      --pos_;
      fail("unsupported type '" + t + "'");
    }
    // A scoped name: resolve from the innermost scope outwards.
    --pos_;
    std::string name = identifier();
    while (accept("::")) name += "::" + identifier();
    for (std::size_t depth = scope_.size() + 1; depth-- > 0;) {
      std::string candidate;
      for (std::size_t k = 0; k < depth; ++k) candidate += scope_[k] + "::";
      candidate += name;
      if (const auto a = aliases_.find(candidate); a != aliases_.end()) return a->second;
      if (schema_.structs_.count(candidate) != 0) {
        Type s;
        s.kind = Kind::kStruct;
        s.name = candidate;
        return s;
      }
      if (schema_.enums_.count(candidate) != 0) {
        Type e;
        e.kind = Kind::kEnum;
        e.name = candidate;
        return e;
      }
    }
    fail("unknown type '" + name + "'");
  }

  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
  std::vector<std::string> scope_;
  std::map<std::string, Type> aliases_;
  Schema schema_;
};

Schema Schema::parse(const std::string& idl_text) { return Parser(idl_text).run(); }

const Struct& Schema::structure(const std::string& scoped_name) const {
  const auto it = structs_.find(scoped_name);
  if (it == structs_.end()) throw Error("the schema has no struct '" + scoped_name + "'");
  return it->second;
}

// ---------------------------------------------------------------------------------------------
// CDR decoding
// ---------------------------------------------------------------------------------------------

namespace {

/// Reads the body of a CDR payload. Alignment is relative to the start of the body (after
/// the 4-byte encapsulation header); XCDR1 aligns 8-byte types to 8, XCDR2 to 4.
class CdrReader {
 public:
  explicit CdrReader(const std::string& bytes) : bytes_(bytes) {
    if (bytes.size() < 4) throw Error("message shorter than its 4-byte CDR header");
    const int id =
        (static_cast<unsigned char>(bytes[0]) << 8) | static_cast<unsigned char>(bytes[1]);
    switch (id) {
      case 0x0000:  // CDR_BE
      case 0x0001:  // CDR_LE
        max_align_ = 8;
        break;
      case 0x0006:  // CDR2_BE (plain XCDR2)
      case 0x0007:  // CDR2_LE
        max_align_ = 4;
        break;
      default:
        throw Error("unsupported CDR encapsulation 0x" + hex(id) +
                    " (only plain CDR and plain XCDR2 are read)");
    }
    little_endian_ = (id & 1) != 0;
  }

  template <class T>
  T read() {
    align(sizeof(T));
    need(sizeof(T));
    unsigned char raw[sizeof(T)];
    std::memcpy(raw, bytes_.data() + 4 + position_, sizeof(T));
    if (!little_endian_) {
      for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(raw[i], raw[sizeof(T) - 1 - i]);
    }
    T value;
    std::memcpy(&value, raw, sizeof(T));
    position_ += sizeof(T);
    return value;
  }

  std::string read_string() {
    const std::uint32_t length = read<std::uint32_t>();  // includes the terminating NUL
    need(length);
    std::string s = bytes_.substr(4 + position_, length);
    position_ += length;
    while (!s.empty() && s.back() == '\0') s.pop_back();
    return s;
  }

 private:
  static std::string hex(int v) {
    char buffer[8];
    std::snprintf(buffer, sizeof buffer, "%04x", v);
    return buffer;
  }
  void align(std::size_t size) {
    const std::size_t a = std::min(size, max_align_);
    position_ = (position_ + a - 1) / a * a;
  }
  void need(std::size_t n) const {
    if (4 + position_ + n > bytes_.size()) {
      throw Error("message ends early: " + std::to_string(bytes_.size()) + " bytes, field at " +
                  std::to_string(4 + position_) + " needs " + std::to_string(n));
    }
  }

  const std::string& bytes_;
  std::size_t position_ = 0;
  std::size_t max_align_ = 8;
  bool little_endian_ = true;
};

template <class T>
std::string number_text(T value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

class Flattener {
 public:
  Flattener(const Schema& schema, CdrReader& reader, std::size_t max_elements)
      : schema_(schema), reader_(reader), max_elements_(max_elements) {}

  void structure(const std::string& name, const std::string& prefix) {
    for (const Member& m : schema_.structure(name).members) {
      value(m.type, prefix.empty() ? m.name : prefix + "." + m.name);
    }
  }

  std::vector<Field> fields;

 private:
  void emit(const std::string& path, std::string text, bool is_text = false) {
    fields.push_back({path, std::move(text), is_text});
  }

  void value(const Type& type, const std::string& path) {
    switch (type.kind) {
      case Kind::kBool:
        emit(path, reader_.read<std::uint8_t>() != 0 ? "1" : "0");
        return;
      case Kind::kOctet:
      case Kind::kUInt8:
        emit(path, number_text(static_cast<unsigned>(reader_.read<std::uint8_t>())));
        return;
      case Kind::kChar:
        emit(path, std::string(1, static_cast<char>(reader_.read<std::uint8_t>())), true);
        return;
      case Kind::kInt8:
        emit(path, number_text(static_cast<int>(reader_.read<std::int8_t>())));
        return;
      case Kind::kInt16:
        emit(path, number_text(reader_.read<std::int16_t>()));
        return;
      case Kind::kUInt16:
        emit(path, number_text(reader_.read<std::uint16_t>()));
        return;
      case Kind::kInt32:
        emit(path, number_text(reader_.read<std::int32_t>()));
        return;
      case Kind::kUInt32:
        emit(path, number_text(reader_.read<std::uint32_t>()));
        return;
      case Kind::kInt64:
        emit(path, number_text(reader_.read<std::int64_t>()));
        return;
      case Kind::kUInt64:
        emit(path, number_text(reader_.read<std::uint64_t>()));
        return;
      case Kind::kFloat:
        emit(path, number_text(reader_.read<float>()));
        return;
      case Kind::kDouble:
        emit(path, number_text(reader_.read<double>()));
        return;
      case Kind::kString:
        emit(path, reader_.read_string(), true);
        return;
      case Kind::kEnum: {
        const std::uint32_t index = reader_.read<std::uint32_t>();
        const auto& names = schema_.enums().at(type.name).enumerators;
        emit(path, index < names.size() ? names[index] : number_text(index), true);
        return;
      }
      case Kind::kStruct:
        structure(type.name, path);
        return;
      case Kind::kSequence: {
        const std::uint32_t count = reader_.read<std::uint32_t>();
        emit(path + ".size", number_text(count));
        // Elements past the exported ones are still read: the fields after them follow.
        for (std::uint32_t i = 0; i < count; ++i) {
          elements(*type.element, path, i);
        }
        return;
      }
      case Kind::kArray:
        for (std::uint32_t i = 0; i < type.bound; ++i) elements(*type.element, path, i);
        return;
    }
  }

  void elements(const Type& element, const std::string& path, std::uint32_t i) {
    const std::size_t before = fields.size();
    value(element, path + "[" + std::to_string(i) + "]");
    if (i >= max_elements_) fields.resize(before);
  }

  const Schema& schema_;
  CdrReader& reader_;
  std::size_t max_elements_;
};

void column_names(const Schema& schema, const Type& type, const std::string& path,
                  const std::map<std::string, std::size_t>& lengths,
                  std::vector<std::string>& out) {
  switch (type.kind) {
    case Kind::kStruct:
      for (const Member& m : schema.structure(type.name).members) {
        column_names(schema, m.type, path.empty() ? m.name : path + "." + m.name, lengths, out);
      }
      return;
    case Kind::kSequence: {
      out.push_back(path + ".size");
      const auto it = lengths.find(path);
      const std::size_t n = it == lengths.end() ? 0 : it->second;
      for (std::size_t i = 0; i < n; ++i) {
        column_names(schema, *type.element, path + "[" + std::to_string(i) + "]", lengths, out);
      }
      return;
    }
    case Kind::kArray:
      for (std::uint32_t i = 0; i < type.bound; ++i) {
        column_names(schema, *type.element, path + "[" + std::to_string(i) + "]", lengths, out);
      }
      return;
    default:
      out.push_back(path);
  }
}

}  // namespace

std::vector<Field> flatten(const Schema& schema, const std::string& type_name,
                           const std::string& cdr_bytes, std::size_t max_sequence_elements) {
  CdrReader reader(cdr_bytes);
  Flattener flattener(schema, reader, max_sequence_elements);
  flattener.structure(type_name, "");
  return std::move(flattener.fields);
}

std::vector<std::string> columns(const Schema& schema, const std::string& type_name,
                                 const std::map<std::string, std::size_t>& sequence_lengths) {
  Type root;
  root.kind = Kind::kStruct;
  root.name = type_name;
  std::vector<std::string> out;
  column_names(schema, root, "", sequence_lengths, out);
  return out;
}

}  // namespace usv::omgidl
