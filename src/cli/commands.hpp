// The turf command line: one function per subcommand, dispatched by main.cpp.
#ifndef TURF_CLI_COMMANDS_HPP
#define TURF_CLI_COMMANDS_HPP

namespace turf {
namespace cli {

// argv[0] is the subcommand's name; returns the process exit status.
int numerics_command(int argc, char** argv);
int ground_command(int argc, char** argv);
int error_analysis_command(int argc, char** argv);
int render_command(int argc, char** argv);
int corpus_command(int argc, char** argv);
int lines_command(int argc, char** argv);
int robots_command(int argc, char** argv);
int lines_experiment_command(int argc, char** argv);
int robots_experiment_command(int argc, char** argv);
int localize_command(int argc, char** argv);
int simulate_command(int argc, char** argv);

}  // namespace cli
}  // namespace turf

#endif  // TURF_CLI_COMMANDS_HPP
