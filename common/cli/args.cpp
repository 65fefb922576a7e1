#include "cli/args.hpp"

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <stdexcept>

namespace usv::cli {

ArgParser::ArgParser(std::string program, std::string summary)
    : program_(std::move(program)), summary_(std::move(summary)) {}

ArgParser::Option& ArgParser::add(const std::string& name) {
  for (const auto& existing : options_) {
    if (existing.name == name) throw std::logic_error("option " + name + " declared twice");
  }
  options_.emplace_back();
  options_.back().name = name;
  return options_.back();
}

void ArgParser::option(const std::string& name, std::string& target, const std::string& help,
                       const std::string& value_name, bool required) {
  Option& opt = add(name);
  opt.help = help;
  opt.value_name = value_name;
  opt.required = required;
  opt.text_target = &target;
  if (!target.empty()) opt.default_text = target;
}

void ArgParser::option(const std::string& name, double& target, const std::string& help,
                       const std::string& value_name, bool required) {
  Option& opt = add(name);
  opt.help = help;
  opt.value_name = value_name;
  opt.required = required;
  opt.number_target = &target;
  std::ostringstream out;
  out << target;
  opt.default_text = out.str();
}

void ArgParser::option(const std::string& name, int& target, const std::string& help,
                       const std::string& value_name, bool required) {
  Option& opt = add(name);
  opt.help = help;
  opt.value_name = value_name;
  opt.required = required;
  opt.integer_target = &target;
  opt.default_text = std::to_string(target);
}

void ArgParser::flag(const std::string& name, bool& target, const std::string& help) {
  Option& opt = add(name);
  opt.help = help;
  opt.is_flag = true;
  opt.flag_target = &target;
}

void ArgParser::epilog(const std::string& text) { epilog_ = text; }

std::string ArgParser::usage() const {
  std::ostringstream out;
  out << "Usage: " << program_;
  for (const auto& opt : options_) {
    if (opt.is_flag) {
      out << " [" << opt.name << "]";
    } else if (opt.required) {
      out << " " << opt.name << " " << opt.value_name;
    } else {
      out << " [" << opt.name << " " << opt.value_name << "]";
    }
  }
  out << "\n\n" << summary_ << "\n\nOptions:\n";
  out << "  --help  show this help and exit\n";
  for (const auto& opt : options_) {
    out << "  " << opt.name;
    if (!opt.is_flag) out << " " << opt.value_name;
    out << "  " << opt.help;
    if (opt.required) {
      out << " (required)";
    } else if (!opt.is_flag && !opt.default_text.empty()) {
      out << " (default " << opt.default_text << ")";
    }
    out << "\n";
  }
  if (!epilog_.empty()) out << "\n" << epilog_ << "\n";
  return out.str();
}

bool ArgParser::given(const std::string& name) const {
  for (const auto& opt : options_) {
    if (opt.name == name) return opt.seen;
  }
  return false;
}

std::string ArgParser::parse(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") return "help";
    std::string value;
    bool has_inline_value = false;
    const auto equals = arg.find('=');
    if (arg.rfind("--", 0) == 0 && equals != std::string::npos) {
      value = arg.substr(equals + 1);
      arg = arg.substr(0, equals);
      has_inline_value = true;
    }
    Option* match = nullptr;
    for (auto& opt : options_) {
      if (opt.name == arg) match = &opt;
    }
    if (match == nullptr) return "unknown argument '" + arg + "'";
    match->seen = true;
    if (match->is_flag) {
      if (has_inline_value) return "option " + arg + " takes no value";
      *match->flag_target = true;
      continue;
    }
    if (!has_inline_value) {
      if (i + 1 >= argc) return "option " + arg + " needs a value (" + match->value_name + ")";
      value = argv[++i];
    }
    if (match->text_target != nullptr) {
      *match->text_target = value;
    } else {
      std::size_t used = 0;
      double number = 0.0;
      try {
        number = std::stod(value, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != value.size() || value.empty() || !std::isfinite(number)) {
        return "option " + arg + ": '" + value + "' is not a number";
      }
      if (match->integer_target != nullptr) {
        if (std::floor(number) != number) {
          return "option " + arg + ": '" + value + "' is not a whole number";
        }
        *match->integer_target = static_cast<int>(number);
      } else {
        *match->number_target = number;
      }
    }
  }
  for (const auto& opt : options_) {
    if (opt.required && !opt.seen) return "missing required option " + opt.name;
  }
  return "";
}

void ArgParser::parse_or_exit(int argc, char** argv) {
  const std::string result = parse(argc, argv);
  if (result.empty()) return;
  if (result == "help") {
    std::cout << usage();
    std::exit(0);
  }
  std::cerr << program_ << ": " << result << "\n\n" << usage();
  std::exit(2);
}

}  // namespace usv::cli
