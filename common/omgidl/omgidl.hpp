#pragma once
// The "omgidl" schemas of a recording, read back: a parser for the subset of OMG IDL 4 the
// stack's topic types use (modules, structs, enums, primitive types, bounded and unbounded
// strings and sequences, fixed arrays, annotations such as @key), and a decoder that walks
// CDR bytes (the plain CDR of the wire, XCDR version 1, little or big endian) with such a
// schema and flattens each message into named fields ("usv_eta.x_m", "contacts[0].stamp_ns").
//
// It is driven by the schema stored in the recording itself, so one exporter serves every
// topic, including recordings made by an older version of the types. No DDS here.
#include <cstdint>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace usv::omgidl {

/// A schema that cannot be parsed, or bytes that do not decode with it.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class Kind {
  kBool,
  kOctet,
  kChar,
  kInt8,
  kUInt8,
  kInt16,
  kUInt16,
  kInt32,
  kUInt32,
  kInt64,
  kUInt64,
  kFloat,
  kDouble,
  kString,
  kEnum,
  kStruct,
  kSequence,
  kArray,
};

struct Type {
  Kind kind = Kind::kInt32;
  std::string name;               // scoped name of a struct or enum ("usv::msg::Pose2D")
  std::shared_ptr<Type> element;  // element type of a sequence or array
  std::uint32_t bound = 0;        // sequence/string bound (0: unbounded), array length
};

struct Member {
  std::string name;
  Type type;
  bool key = false;  // @key
};

struct Struct {
  std::string name;  // scoped
  std::vector<Member> members;
};

struct Enum {
  std::string name;                      // scoped
  std::vector<std::string> enumerators;  // in declaration order (value = index)
};

/// Every struct and enum of one IDL text, by scoped name.
class Schema {
 public:
  /// Parses IDL text; throws Error naming the line of the first problem.
  static Schema parse(const std::string& idl_text);

  const Struct& structure(const std::string& scoped_name) const;
  bool has_struct(const std::string& scoped_name) const { return structs_.count(scoped_name) != 0; }
  const std::map<std::string, Struct>& structs() const { return structs_; }
  const std::map<std::string, Enum>& enums() const { return enums_; }

 private:
  friend class Parser;
  std::map<std::string, Struct> structs_;
  std::map<std::string, Enum> enums_;
};

/// One flattened field of a message: its dotted path and its value as text (numbers in
/// shortest round-trip form, booleans 0/1, enums by enumerator name, strings as they are).
struct Field {
  std::string path;
  std::string value;
  bool is_text = false;  // a string or enum (needs quoting in CSV when it contains commas)
};

/// Decodes one CDR message of struct `type_name` (encapsulation header included, as the
/// recorder stores it) into its fields in declaration order. A sequence yields "path.size"
/// and then its elements "path[i]..." for the first `max_sequence_elements` of them.
/// Throws Error for bytes that end early or carry an unknown encapsulation.
std::vector<Field> flatten(const Schema& schema, const std::string& type_name,
                           const std::string& cdr_bytes, std::size_t max_sequence_elements = 16);

/// The column names flatten() would produce for a message whose sequences hold the given
/// numbers of elements (by "path" of the sequence; absent: 0), in the same order.
std::vector<std::string> columns(const Schema& schema, const std::string& type_name,
                                 const std::map<std::string, std::size_t>& sequence_lengths);

}  // namespace usv::omgidl
