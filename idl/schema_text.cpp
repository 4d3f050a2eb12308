// Build tool: writes the header that holds each IDL type's schema text, for
// a recording to carry (MCAP's omgidl encoding): every #include resolved in
// place, once, and no preprocessor line left, since readers such as
// Foxglove's IDL parser read none.
//   schema_text OUT.hpp IDL_DIR File.idl...
#include <fstream>
#include <iostream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

namespace {

std::string resolve(const std::string& dir, const std::string& name, std::set<std::string>& seen) {
  if (!seen.insert(name).second) return "";
  std::ifstream in(dir + "/" + name);
  if (!in) throw std::runtime_error("cannot read " + dir + "/" + name);
  static const std::regex include(R"re(^\s*#\s*include\s*"([^"]+)")re");
  static const std::regex directive(R"(^\s*#)");
  std::string text, line;
  std::smatch m;
  while (std::getline(in, line)) {
    if (std::regex_search(line, m, include)) {
      text += resolve(dir, m[1], seen);
    } else if (!std::regex_search(line, directive)) {
      text += line + "\n";
    }
  }
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::cerr << "usage: schema_text OUT.hpp IDL_DIR File.idl...\n";
    return 2;
  }
  try {
    std::ostringstream body;
    for (int i = 3; i < argc; ++i) {
      std::set<std::string> seen;
      const std::string text = resolve(argv[2], argv[i], seen);
      static const std::regex structure(R"(\bstruct\s+([A-Za-z_]\w*))");
      for (std::sregex_iterator it(text.begin(), text.end(), structure), end; it != end; ++it) {
        body << "    {\"ddsbot::msg::" << (*it)[1] << "\", R\"ddsbot_idl(" << text
             << ")ddsbot_idl\"},\n";
      }
    }
    std::ofstream out(argv[1]);
    out << "// Generated at build time by idl/schema_text.cpp from idl/*.idl: do not edit.\n"
           "#pragma once\n\n#include <string_view>\n\nnamespace ddsbot::msg {\n\n"
           "struct SchemaText {\n"
           "  std::string_view type_name;  // fully qualified, e.g. ddsbot::msg::WheelState\n"
           "  std::string_view idl;        // includes resolved, no preprocessor lines\n"
           "};\n\ninline constexpr SchemaText kSchemaTexts[] = {\n"
        << body.str() << "};\n\n}  // namespace ddsbot::msg\n";
    return out.flush() ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "schema_text: " << e.what() << "\n";
    return 1;
  }
}
