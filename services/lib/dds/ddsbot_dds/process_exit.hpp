// How a process that used DDS ends, once every participant it made is gone.
//
// Fast DDS 2.9's DomainParticipantFactory, a static object, sleeps 100 ms
// in its destructor (it gives its threads time to finish, though none is
// left once the participants are deleted): every service of every run, and
// every launcher, paid that at exit, which a sweep of many short runs feels.
// So the process ends here: the C and C++ streams flushed, no static
// destructors. Built with AddressSanitizer it exits normally, so that the
// leak check, which runs at exit, still sees everything.
#pragma once

namespace ddsbot::dds {

[[noreturn]] void end_process(int exit_code);

}  // namespace ddsbot::dds
