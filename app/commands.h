// One file per `candela` sub-command. Each registers its options on the CLI11 app and returns the
// function that runs it once parsing succeeded. Runners throw InputError / IoError; cli.cpp
// catches and maps them to exit codes (2 and 1).
#pragma once

#include <functional>

namespace CLI {
class App;
}

namespace candela {

using CommandRunner = std::function<int()>;

// Each adds one sub-command to `app` and returns the runner bound to its parsed options.
CommandRunner registerSpectrumCommand(CLI::App& app);
CommandRunner registerConvertCommand(CLI::App& app);
CommandRunner registerMeasureCommand(CLI::App& app);
CommandRunner registerRenderCommand(CLI::App& app);
CommandRunner registerCompareCommand(CLI::App& app);
CommandRunner registerPipelineCheckCommand(CLI::App& app);
CommandRunner registerValidateCommand(CLI::App& app);
CommandRunner registerImportCommand(CLI::App& app);

// Option checks with messages a user can read ("must be > 0, got -1"), where CLI11's own
// PositiveNumber prints its range as a 300-digit number.
std::function<std::string(const std::string&)> greaterThan(double bound);
std::function<std::string(const std::string&)> atLeast(double bound);
// An integer in [lo, hi] ("must be in [1, 1024], got 100000").
std::function<std::string(const std::string&)> integerIn(long long lo, long long hi);

// The most worker threads --threads takes: more is no use on any machine Candela runs on, and
// far more (100 000) made thread creation fail late, after the render, at the EXR write.
inline constexpr int kMaxThreads = 1024;

struct RunOverrides;
// --spp, --seed, --threads for the commands that run a scene.
void addRunOptions(CLI::App* sub, RunOverrides& run);

}  // namespace candela
