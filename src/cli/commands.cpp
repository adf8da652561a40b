// The subcommands of `turf`, in the order `turf help` lists them.
#include "cli/command.hpp"

namespace turf {
namespace cli {

void add_numerics_command(CLI::App* app, int* exit_status);
void add_ground_command(CLI::App* app, int* exit_status);
void add_error_analysis_command(CLI::App* app, int* exit_status);
void add_render_command(CLI::App* app, int* exit_status);
void add_corpus_command(CLI::App* app, int* exit_status);
void add_lines_command(CLI::App* app, int* exit_status);
void add_robots_command(CLI::App* app, int* exit_status);
void add_landmarks_command(CLI::App* app, int* exit_status);
void add_lines_experiment_command(CLI::App* app, int* exit_status);
void add_robots_experiment_command(CLI::App* app, int* exit_status);
void add_landmarks_experiment_command(CLI::App* app, int* exit_status);
void add_localize_command(CLI::App* app, int* exit_status);
void add_simulate_command(CLI::App* app, int* exit_status);

const Command kCommands[] = {
    {"numerics", "accuracy of the integer numerics against libm", add_numerics_command},
    {"ground", "image point -> field point and image tilt", add_ground_command},
    {"error-analysis", "thesis sec. 5.2 (Fig. 5.1-5.3): CSV files or the 10% distances", add_error_analysis_command},
    {"render", "one synthetic frame with its truth", add_render_command},
    {"corpus", "the deterministic scenario corpus", add_corpus_command},
    {"lines", "walls and lines of a frame and their (lambda, zeta)", add_lines_command},
    {"robots", "other robots of a frame and where they stand", add_robots_command},
    {"landmarks", "landmark pillars of a frame, their distance and bearing", add_landmarks_command},
    {"lines-experiment", "the thesis's wall/line experiments on a corpus", add_lines_experiment_command},
    {"robots-experiment", "the thesis's robot-distance experiment on a corpus", add_robots_experiment_command},
    {"landmarks-experiment", "the landmark step's accuracy on a corpus", add_landmarks_experiment_command},
    {"localize", "Sensor Resetting Localization over a log of steps, a JSON line each", add_localize_command},
    {"simulate", "the thesis's task experiments in closed loop", add_simulate_command},
};
const std::size_t kCommandCount = sizeof kCommands / sizeof kCommands[0];

}  // namespace cli
}  // namespace turf
