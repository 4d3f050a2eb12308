// The live page (live_page.html), built into the program: one
// self-contained file, so that nothing the page needs leaves the machine.
#pragma once

#include <string>

namespace ddsbot::bridge {

const std::string& live_page_html();

}  // namespace ddsbot::bridge
