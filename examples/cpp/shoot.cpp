// shoot: loads a scene, adjusts its rough camera onto the rule-of-thirds line for every frame,
// and writes the trajectory JSON (the adjusted camera per frame plus composition metrics).
// Usage: shoot SCENE.json OUT.json
#include "cinecam.hpp"

#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

int main(int argc, char** argv) {
    if (argc != 3) {
        std::cerr << "usage: " << argv[0] << " SCENE.json OUT.json\n";
        return 2;
    }
    try {
        cinecam::check_abi();
        std::ifstream in(argv[1], std::ios::binary);
        if (!in) throw std::runtime_error(std::string("cannot read ") + argv[1]);
        std::stringstream text;
        text << in.rdbuf();
        const cinecam::scene scene(text.str());
        const cinecam::exact_adjustor adjustor;
        const std::vector<float> frames = scene.frames();

        // Each frame's pose gets its own adjustment of the same rough camera; a frame where the
        // actor is off frame keeps the previous frame's camera.
        std::vector<float> cameras;
        cameras.reserve(scene.frame_count() * CINECAM_PLACEMENT_FLOATS);
        cinecam::placement current = scene.camera();
        std::size_t solved = 0;
        for (std::size_t t = 0; t < scene.frame_count(); t++) {
            cinecam_adjust_report report;
            try {
                current = adjustor.adjust(scene.intrinsics(), scene.camera(), frames.data() + t * CINECAM_POSE_FLOATS,
                                          CINECAM_POSE_FLOATS, &report);
                solved += report.solved;
            } catch (const cinecam::error& e) {
                if (e.status() != CINECAM_STATUS_NO_JOINT_ON_FRAME) throw;
            }
            cameras.insert(cameras.end(), current.begin(), current.end());
        }
        std::ofstream(argv[2], std::ios::binary) << scene.trajectory_json(cameras) << '\n';
        std::printf("%zu frames, %zu solved, trajectory written to %s\n", scene.frame_count(), solved, argv[2]);
        return 0;
    } catch (const cinecam::error& e) {
        std::cerr << "cinecam error " << e.status() << ": " << e.what() << '\n';
    } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << '\n';
    }
    return 1;
}
