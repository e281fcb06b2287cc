// libsystemc's main() calls sc_main, so linking SystemC needs one; in a
// harness the program's own main (libFuzzer's or replay_main.cpp) comes first
// and this is never called.
extern "C" int sc_main(int, char**) { return 0; }  // C linkage, as <systemc> declares it
