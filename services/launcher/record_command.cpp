#include "record_command.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "child_process.hpp"
#include "ddsbot_common/run_id.hpp"

namespace ddsbot::launcher {

void add_record_options(CLI::App& command, RecordRequest& request) {
  command.add_option("config", request.config_path, "the run's graph config")->required();
  command
      .add_option("--run-id", request.run_id,
                  "the run to record: the id `ddsbot launch` printed first")
      ->required()
      ->check([](const std::string& id) { return check_run_id(id); });
  command.add_option("-o,--out", request.out_dir, "folder for recording.tsv and recording.mat")
      ->required();
  command.add_option("--domain", request.domain_id, "DDS domain id, as given to launch")
      ->check(CLI::Range(0, 232));
}

int exec_recorder(const RecordRequest& request) {
  const std::optional<std::string> program = find_executable("ddsbot-recorder");
  if (!program) throw std::runtime_error("ddsbot-recorder not found next to ddsbot or on PATH");
  std::vector<std::string> args{*program,       "--config", request.config_path,
                                "--name",       "recorder", "--run-id",
                                request.run_id, "--out",    request.out_dir};
  if (request.domain_id) {
    args.push_back("--domain");
    args.push_back(std::to_string(*request.domain_id));
  }
  std::vector<char*> argv;
  for (std::string& arg : args) argv.push_back(arg.data());
  argv.push_back(nullptr);
  execv(program->c_str(), argv.data());
  throw std::runtime_error("cannot start " + *program + ": " + std::strerror(errno));
}

}  // namespace ddsbot::launcher
