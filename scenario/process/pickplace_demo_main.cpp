// pickplace-demo: the robot picks the cup from the sink counter, carries it to the meal table
// and puts it down, printing every primitive's outcome as a JSON line and writing
// before/after pictures. Exit code 0 on success, 1 when a primitive failed, 2 on bad input.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>

#include "scenario/process/pickplace_demo.h"

int main(int argc, char** argv) {
  CLI::App app{"Pick up a cup, carry it across the kitchen and put it down on the table"};
  autoexp::scenario::PickPlaceDemoOptions options;
  app.add_option("--models", options.models_dir,
                 "folder of kitchen.xml and robot.xml (default scenario/models)");
  app.add_option("--robot", options.robot, "robot YAML (default scenario/process/pr2_robot.yaml)");
  app.add_option("--before", options.before_png, "PNG written before the pick");
  app.add_option("--after", options.after_png, "PNG written after the put-down");
  app.add_option("--seed", options.seed, "seed of the motion queries");
  CLI11_PARSE(app, argc, argv);
  try {
    const auto result = autoexp::scenario::run_pickplace_demo(options);
    for (const auto& o : result.outcomes) std::cout << to_json(o).dump() << "\n";
    std::printf(
        "pickplace-demo: %s; carried %.2f m, in-hand displacement %.4f m, placement error %.4f m, "
        "tilt %.4f rad, %.1f s simulated\n",
        result.success ? "success" : "FAILED", result.carried_distance, result.in_hand_displacement,
        result.placement_error, result.tilt, result.simulated_time);
    return result.success ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pickplace-demo: %s\n", e.what());
    return 2;
  }
}
