#pragma once
// The one command-line parser of the project: every executable declares its options here,
// so that every executable answers --help the same way (DESIGN.md section 6).
//
//   cli::ArgParser args("usv-replay", "Drive the vessel model open-loop with a log's demands.");
//   args.option("--model", model_path, "vessel model YAML", "FILE", /*required=*/true);
//   args.parse_or_exit(argc, argv);   // --help prints and exits 0; bad input exits 2
#include <string>
#include <vector>

namespace usv::cli {

class ArgParser {
 public:
  ArgParser(std::string program, std::string summary);

  void option(const std::string& name, std::string& target, const std::string& help,
              const std::string& value_name = "VALUE", bool required = false);
  void option(const std::string& name, double& target, const std::string& help,
              const std::string& value_name = "NUMBER", bool required = false);
  void option(const std::string& name, int& target, const std::string& help,
              const std::string& value_name = "N", bool required = false);
  void flag(const std::string& name, bool& target, const std::string& help);
  /// Free text appended to --help (examples, exit codes).
  void epilog(const std::string& text);

  /// Parses; on --help prints usage to stdout and exits 0; on an error prints it with the
  /// usage to stderr and exits 2.
  void parse_or_exit(int argc, char** argv);
  /// Parses without exiting: returns "" on success, "help" for --help, else the error text.
  std::string parse(int argc, char** argv);

  std::string usage() const;
  /// Whether an option was given on the command line (not just defaulted).
  bool given(const std::string& name) const;

 private:
  struct Option {
    std::string name;
    std::string help;
    std::string value_name;
    std::string default_text;
    bool required = false;
    bool is_flag = false;
    bool seen = false;
    std::string* text_target = nullptr;
    double* number_target = nullptr;
    int* integer_target = nullptr;
    bool* flag_target = nullptr;
  };
  Option& add(const std::string& name);

  std::string program_;
  std::string summary_;
  std::string epilog_;
  std::vector<Option> options_;
};

}  // namespace usv::cli
