// `stereovp batch`: many runs from one process image, for `stereovp sweep`.
//
// A sweep point costs a process: exec, the dynamic loader binding libsystemc's
// and libstdc++'s symbols, static constructors (about 15 ms of CPU, a quarter
// of a timing-only census point). The batch server pays that once. It reads
// one request per line on stdin, a JSON object
//     {"argv": ["run", CONFIG, ...], "stdout": FILE, "stderr": FILE}
// forks, and the child runs `stereovp ARGV...` exactly as a new process would
// from main(): the server itself never enters SystemC, so each child elaborates
// a fresh simulation context. One JSON line answers each request on stdout:
//     {"status": N}  (the run's exit status)  or  {"signal": S}
// A request that cannot be run (bad JSON, an output file that cannot be
// opened) is answered {"error": "..."}. The server ends at the end of stdin,
// or, killing the run in progress, when the reader of its answers has gone.
#pragma once

namespace stereovp {

/// `entry` is what a process runs after main()'s own set-up (SystemC's
/// sc_elab_and_sim); the server's argv (argv[1] == "batch") takes no options.
int batch_server(int argc, char** argv, int (*entry)(int, char**));

}  // namespace stereovp
