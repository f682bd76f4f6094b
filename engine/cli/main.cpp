// sdomain: the command-line front end. All the work happens in cli::run.
#include "cli/command.h"

#include <iostream>

int main(int argc, char** argv) {
    std::ios::sync_with_stdio(false);
    std::vector<std::string> args(argv + 1, argv + argc);
    int status = sdomain::cli::run(args, std::cout, std::cerr);
    std::cout.flush();
    return status;
}
