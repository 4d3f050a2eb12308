#include "commands/params.hpp"

#include <cstdio>

#include "ddsbot_config/param_reference.hpp"

namespace ddsbot::launcher {

CLI::App* add_params_command(CLI::App& app, ParamsRequest& request) {
  CLI::App* params =
      app.add_subcommand("params", "print every config key: type, default, unit, range, meaning");
  params->add_flag("--markdown", request.markdown, "as the Markdown table of the docs");
  return params;
}

int run_params(const ParamsRequest& request) {
  const auto groups = config::param_reference();
  std::fputs((request.markdown ? config::render_reference_markdown(groups)
                               : config::render_reference_text(groups))
                 .c_str(),
             stdout);
  return 0;
}

}  // namespace ddsbot::launcher
