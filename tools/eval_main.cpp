// Stand-alone front end of the accuracy metric (the same code `stereovp eval` calls).
#include <string>
#include <vector>

#include "tools/eval.h"

int main(int argc, char** argv) {
  return stereovp::eval::run_eval_cli(std::vector<std::string>(argv + 1, argv + argc));
}
