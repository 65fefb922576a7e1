# Generates usv_idl/types.hpp and types.cpp from the IDL files in IDL_DIR (run with -P).
#   types.hpp: usv::idl::TypeSupport<T> for every struct T of module usv::msg, and the
#              declarations of the IDL text look-ups.
#   types.cpp: the IDL text of each file with its #include "x.idl" lines replaced by the
#              included text (each file once), for self-contained MCAP "omgidl" schemas.
cmake_minimum_required(VERSION 3.22)
file(GLOB idl_files ${IDL_DIR}/*.idl)
list(SORT idl_files)

# resolve_idl(FILE OUT_VAR VISITED_VAR): the text of FILE with includes resolved.
function(resolve_idl file out_var visited_var)
  set(visited ${${visited_var}})
  file(STRINGS ${file} lines)
  file(READ ${file} text)
  set(prefix "")
  string(REGEX MATCHALL "#include \"[A-Za-z0-9_]+\\.idl\"" includes "${text}")
  foreach(inc ${includes})
    string(REGEX REPLACE "#include \"([A-Za-z0-9_]+\\.idl)\"" "\\1" inc_name "${inc}")
    if(NOT inc_name IN_LIST visited)
      list(APPEND visited ${inc_name})
      resolve_idl(${IDL_DIR}/${inc_name} inc_text visited)
      string(APPEND prefix "${inc_text}\n")
    endif()
    string(REPLACE "${inc}" "// (${inc_name} inlined above)" text "${text}")
  endforeach()
  set(${out_var} "${prefix}${text}" PARENT_SCOPE)
  set(${visited_var} ${visited} PARENT_SCOPE)
endfunction()

set(hpp "// Generated from idl/*.idl by idl/embed_idl.cmake. Do not edit.\n#pragma once\n")
string(APPEND hpp "#include <string>\n#include <vector>\n\n")
set(traits "")
set(cpp "// Generated from idl/*.idl by idl/embed_idl.cmake. Do not edit.\n")
string(APPEND cpp "#include \"usv_idl/types.hpp\"\n\nnamespace usv::idl {\nnamespace {\n")
set(table "")
set(file_table "")
set(index 0)
foreach(idl ${idl_files})
  get_filename_component(stem ${idl} NAME_WE)
  get_filename_component(name ${idl} NAME)
  file(READ ${idl} raw_text)
  if(NOT raw_text MATCHES "module usv[ \t\r\n]*{[ \t\r\n]*module msg")
    message(FATAL_ERROR "${name}: types must live in module usv { module msg { ... } }")
  endif()
  string(APPEND hpp "#include \"${stem}PubSubTypes.h\"\n")
  set(visited ${name})
  resolve_idl(${idl} resolved visited)
  if(resolved MATCHES "\\)usv_idl\"")
    message(FATAL_ERROR "${name}: contains the raw-string delimiter )usv_idl\"")
  endif()
  string(APPEND cpp "const char* const kFile${index} = R\"usv_idl(${resolved})usv_idl\";\n")
  string(APPEND file_table "    {\"${name}\", kFile${index}},\n")
  # Strip comments before looking for struct names.
  string(REGEX REPLACE "//[^\n]*" "" code "${raw_text}")
  string(REGEX MATCHALL "struct[ \t\r\n]+[A-Za-z_][A-Za-z0-9_]*[ \t\r\n]*{" structs "${code}")
  foreach(s ${structs})
    string(REGEX REPLACE "struct[ \t\r\n]+([A-Za-z_][A-Za-z0-9_]*).*" "\\1" type "${s}")
    string(APPEND traits "template <>\nstruct TypeSupport<usv::msg::${type}> {\n"
           "  using PubSubType = usv::msg::${type}PubSubType;\n"
           "  static constexpr const char* kTypeName = \"usv::msg::${type}\";\n"
           "  static constexpr const char* kIdlFile = \"${name}\";\n};\n")
    string(APPEND table "    {\"usv::msg::${type}\", \"${name}\", kFile${index}},\n")
  endforeach()
  math(EXPR index "${index} + 1")
endforeach()

string(APPEND hpp "
namespace usv::idl {

/// The fastddsgen type support of message type T, and its DDS type name.
template <class T>
struct TypeSupport;

${traits}
/// One IDL type: its DDS type name, the IDL file it is declared in, and that file's text
/// with its includes inlined (a self-contained \"omgidl\" schema).
struct IdlType {
  const char* type_name;
  const char* idl_file;
  const char* idl_text;
};

/// Every struct declared in idl/*.idl.
const std::vector<IdlType>& all_types();
/// The self-contained IDL text that declares `type_name` (e.g. \"usv::msg::NavState\");
/// empty if the type is unknown.
std::string idl_text_for_type(const std::string& type_name);
/// The self-contained IDL text of one file (e.g. \"navigation.idl\"); empty if unknown.
std::string idl_text_for_file(const std::string& idl_file);

}  // namespace usv::idl
")
string(APPEND cpp "
struct IdlFile {
  const char* name;
  const char* text;
};
const IdlFile kFiles[] = {
${file_table}};

}  // namespace

const std::vector<IdlType>& all_types() {
  static const std::vector<IdlType> types = {
${table}  };
  return types;
}

std::string idl_text_for_type(const std::string& type_name) {
  for (const auto& type : all_types()) {
    if (type_name == type.type_name) return type.idl_text;
  }
  return {};
}

std::string idl_text_for_file(const std::string& idl_file) {
  for (const auto& file : kFiles) {
    if (idl_file == file.name) return file.text;
  }
  return {};
}

}  // namespace usv::idl
")
# Write only when changed, so that dependants are not rebuilt needlessly.
file(WRITE ${OUT_HPP}.tmp "${hpp}")
file(WRITE ${OUT_CPP}.tmp "${cpp}")
file(COPY_FILE ${OUT_HPP}.tmp ${OUT_HPP} ONLY_IF_DIFFERENT)
file(COPY_FILE ${OUT_CPP}.tmp ${OUT_CPP} ONLY_IF_DIFFERENT)
file(REMOVE ${OUT_HPP}.tmp ${OUT_CPP}.tmp)
