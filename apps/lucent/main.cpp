// lucent: run, validate and inspect Lucent networks headless.
#include <iostream>
#include <string>
#include <vector>

#include "apps/lucent/cli.h"
#include "core/error.h"

namespace {

const char* kUsage =
    "usage: lucent COMMAND [ARGS]\n"
    "\n"
    "commands:\n"
    "  run NETWORK       evaluate a network headless (writers write their files)\n"
    "  validate NETWORK  check a network file; each problem as file:line\n"
    "  list              the processor types with their ports and properties\n"
    "  info VOLUME       dimensions, voxel type, spacing, value range, memory of a volume\n"
    "  compare A B       image error metrics (RMSE, PSNR, SSIM, max, NaN pixels), heat map\n"
    "  sweep NETWORK     render every combination of --vary values; error against time\n"
    "  gradients         each gradient estimator against an analytic gradient\n"
    "  bench NETWORK     frame times per processor: medians, spreads, GPU memory\n"
    "  colorbleeding     color bleeding: preprocessing, frame cost and clustering error tables\n"
    "  help [COMMAND]    this text, or a command's options\n"
    "\n"
    "'lucent COMMAND --help' describes each command.\n";

}  // namespace

int main(int argc, char** argv) {
    std::vector<std::string> args(argv + 1, argv + argc);
    if (args.empty()) {
        std::cerr << kUsage;
        return 2;
    }
    std::string command = args.front();
    args.erase(args.begin());
    if (command == "--help" || command == "-h") {
        std::cout << kUsage;
        return 0;
    }
    if (command == "help") {
        if (args.empty()) {
            std::cout << kUsage;
            return 0;
        }
        command = args.front();
        args = {"--help"};
    }
    lucent::cli::Args a(command, args);
    try {
        if (command == "run") return lucent::cli::runCommand(a);
        if (command == "validate") return lucent::cli::validateCommand(a);
        if (command == "list") return lucent::cli::listCommand(a);
        if (command == "info") return lucent::cli::infoCommand(a);
        if (command == "compare") return lucent::cli::compareCommand(a);
        if (command == "sweep") return lucent::cli::sweepCommand(a);
        if (command == "gradients") return lucent::cli::gradientsCommand(a);
        if (command == "bench") return lucent::cli::benchCommand(a);
        if (command == "colorbleeding") return lucent::cli::colorBleedingCommand(a);
        std::cerr << "lucent: unknown command '" << command
                  << "' (commands: run, validate, list, info, compare, sweep, gradients, bench, colorbleeding, help)\n";
        return 2;
    } catch (const lucent::cli::UsageError& e) {
        std::cerr << "lucent " << command << ": " << e.what() << "\n"
                  << "see 'lucent " << command << " --help'\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "lucent " << command << ": error: " << e.what() << "\n";
        return 1;
    }
}
