// One gnuplot process, fed its script on stdin.
//
// Why gnuplot rather than image code of our own: it is a well-kept Debian
// package (gnuplot-nox, no X11), it writes PNG, SVG and animated GIF with
// anti-aliased text, real fonts, legends and tick labelling that would take
// thousands of lines to write and test by hand, and a figure's script can be
// read (and rerun) by anyone who knows gnuplot.
#pragma once

#include <sys/types.h>

#include <string>
#include <string_view>

namespace ddsbot::plot {

// `text` as a gnuplot single-quoted string literal: quotes doubled, control
// characters (a newline would end the command) turned into spaces. Single
// quotes expand neither backslashes nor macros; the figures use noenhanced
// text, so ^ _ { } @ print as themselves.
std::string quote(std::string_view text);

// `value` for a datablock row: %.9g, or NaN (gnuplot leaves a gap there).
std::string number(double value);

class Gnuplot {
 public:
  // Starts `program` (looked up in PATH) with a pipe on its stdin; throws
  // std::runtime_error "gnuplot not found: apt-get install gnuplot-nox" when
  // there is no such program. `what` names the job in error messages.
  explicit Gnuplot(std::string what, const std::string& program = "gnuplot");
  ~Gnuplot();  // kills gnuplot if finish() was not reached
  Gnuplot(const Gnuplot&) = delete;
  Gnuplot& operator=(const Gnuplot&) = delete;

  // Blocks while gnuplot is busy (the pipe's buffer is small), so the amount
  // written follows the amount drawn; throws once gnuplot has gone.
  void write(std::string_view text);
  // Ends the script, waits, and throws std::runtime_error with gnuplot's own
  // message when it failed (gnuplot exits 1 on the first error of a script).
  void finish();

 private:
  [[noreturn]] void fail(const std::string& why);
  std::string error_output();
  void reap();

  std::string what_;
  pid_t pid_ = -1;
  int input_ = -1;   // our end of gnuplot's stdin
  int errors_ = -1;  // an unlinked temporary file holding gnuplot's stdout and stderr
};

// The whole script at once.
void run_gnuplot(const std::string& what, std::string_view script,
                 const std::string& program = "gnuplot");

}  // namespace ddsbot::plot
