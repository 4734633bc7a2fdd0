/* C11 test of the cinecam ABI: compiled with -Wall -Wextra -Werror against
 * include/cinecam.h and linked to the cdylib by tests/c_abi.rs.
 * Usage: test_abi EXAMPLE_SCENE.json G_WEIGHTS.safetensors PSI_WEIGHTS.safetensors
 * (the weights may be untrained: this tests the ABI, not the models) */
#include "cinecam.h"

#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int failures = 0;
static int checks = 0;

#define CHECK(cond)                                                                \
    do {                                                                           \
        checks++;                                                                  \
        if (!(cond)) {                                                             \
            failures++;                                                            \
            fprintf(stderr, "%s:%d: check failed: %s (last error: %s)\n", __FILE__, \
                    __LINE__, #cond, cinecam_last_error_message());                \
        }                                                                          \
    } while (0)

static char *read_file(const char *path, size_t *len) {
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *buf = malloc((size_t)n);
    if (buf && fread(buf, 1, (size_t)n, f) != (size_t)n) {
        free(buf);
        buf = NULL;
    }
    fclose(f);
    *len = (size_t)n;
    return buf;
}

static int message_contains(const char *needle) {
    return strstr(cinecam_last_error_message(), needle) != NULL;
}

typedef struct {
    const cinecam_exact_adjustor *adjustor;
    const cinecam_intrinsics *intrinsics;
    const float *camera;
    const float *frames;
    size_t frame_count;
    const float *expected; /* frame_count x 6 from the single-threaded run */
    int mismatches;
} thread_job;

static void *adjust_all(void *arg) {
    thread_job *job = arg;
    for (int round = 0; round < 5; round++) {
        for (size_t t = 0; t < job->frame_count; t += 5) {
            float out[6];
            cinecam_status s = cinecam_exact_adjust(job->adjustor, job->intrinsics, job->camera, 6,
                                                    job->frames + t * CINECAM_POSE_FLOATS,
                                                    CINECAM_POSE_FLOATS, out, 6, NULL);
            if (s != CINECAM_STATUS_OK || memcmp(out, job->expected + t * 6, sizeof out) != 0)
                job->mismatches++;
        }
    }
    return NULL;
}

int main(int argc, char **argv) {
    if (argc < 4) {
        fprintf(stderr, "usage: %s SCENE.json G.safetensors PSI.safetensors\n", argv[0]);
        return 2;
    }
    /* Version and ABI. */
    CHECK(cinecam_abi_version() == CINECAM_ABI_VERSION);
    CHECK(cinecam_check_abi(CINECAM_ABI_VERSION) == CINECAM_STATUS_OK);
    CHECK(cinecam_check_abi(CINECAM_ABI_VERSION + 1) == CINECAM_STATUS_ABI_MISMATCH);
    CHECK(message_contains("ABI"));
    CHECK(strncmp(cinecam_version(), "0.", 2) == 0);

    /* Intrinsics. */
    cinecam_intrinsics intr;
    CHECK(cinecam_intrinsics_default(&intr) == CINECAM_STATUS_OK);
    CHECK(intr.width_px == 1920 && intr.height_px == 1080 && intr.focal_length_mm == 35.0f);
    float vfov = 0, hfov = 0;
    CHECK(cinecam_intrinsics_fov(&intr, &vfov, &hfov) == CINECAM_STATUS_OK);
    CHECK(fabsf(vfov - 32.27f) < 0.01f && hfov > vfov);
    cinecam_intrinsics bad = intr;
    bad.focal_length_mm = 0.0f;
    CHECK(cinecam_intrinsics_fov(&bad, &vfov, &hfov) == CINECAM_STATUS_INVALID_ARGUMENT);
    CHECK(message_contains("focal_length_mm"));
    bad = intr;
    bad.gate_fit = 9;
    CHECK(cinecam_intrinsics_fov(&bad, &vfov, &hfov) == CINECAM_STATUS_INVALID_ARGUMENT);

    /* Scene from JSON. */
    size_t json_len = 0;
    char *json = read_file(argv[1], &json_len);
    CHECK(json != NULL);
    if (!json) return 1;
    cinecam_scene *scene = NULL;
    CHECK(cinecam_scene_from_json(json, json_len, &scene) == CINECAM_STATUS_OK);
    cinecam_scene_info info;
    CHECK(cinecam_scene_get_info(scene, &info) == CINECAM_STATUS_OK);
    CHECK(info.frame_count == 150 && info.fps == 30.0f && info.emotion > 0.0f);
    float *frames = malloc(info.frame_count * CINECAM_POSE_FLOATS * sizeof(float));
    CHECK(cinecam_scene_get_frames(scene, frames, info.frame_count * CINECAM_POSE_FLOATS) == CINECAM_STATUS_OK);
    CHECK(cinecam_scene_get_frames(scene, frames, 7) == CINECAM_STATUS_INVALID_LENGTH);
    cinecam_scene *broken = (cinecam_scene *)0x1;
    CHECK(cinecam_scene_from_json("{\"format\": ", 11, &broken) == CINECAM_STATUS_PARSE_ERROR);
    CHECK(broken == NULL && message_contains("line 1"));
    const char *short_joint = "{\"format\":\"cinecam-scene\",\"version\":1,\"camera\":[0,1,3,180,0,0],\"actor\":{\"frames\":[[[0,1,0,0,0]]]}}";
    CHECK(cinecam_scene_from_json(short_joint, strlen(short_joint), &broken) == CINECAM_STATUS_PARSE_ERROR);
    CHECK(message_contains("actor.frames[0]"));

    /* Projection: the camera's own target lands in the centre of the frame. */
    float uv[42];
    uint8_t visible[21];
    CHECK(cinecam_project_pose(&intr, info.camera, 6, frames, CINECAM_POSE_FLOATS, uv, 42, visible, 21) == CINECAM_STATUS_OK);
    int on = 0;
    for (int j = 0; j < 21; j++) on += visible[j];
    CHECK(on > 0);
    CHECK(cinecam_project_pose(&intr, info.camera, 5, frames, CINECAM_POSE_FLOATS, uv, 42, visible, 21) == CINECAM_STATUS_INVALID_LENGTH);
    CHECK(message_contains("camera: expected 6"));
    CHECK(cinecam_project_pose(&intr, info.camera, 6, NULL, CINECAM_POSE_FLOATS, uv, 42, visible, 21) == CINECAM_STATUS_NULL_POINTER);
    CHECK(message_contains("pose is NULL"));

    /* Composition. */
    cinecam_composition comp;
    CHECK(cinecam_evaluate_composition(&intr, info.camera, 6, frames, CINECAM_POSE_FLOATS, NULL, &comp) == CINECAM_STATUS_OK);
    CHECK(comp.has_body_centre == 1 && comp.rotsft_px > 1.0f && comp.visible_count == (uint32_t)on);
    float nan_pose[CINECAM_POSE_FLOATS];
    memcpy(nan_pose, frames, sizeof nan_pose);
    nan_pose[3 * 6 + 1] = NAN;
    CHECK(cinecam_evaluate_composition(&intr, info.camera, 6, nan_pose, CINECAM_POSE_FLOATS, NULL, &comp) == CINECAM_STATUS_NON_FINITE);
    CHECK(message_contains("pose[3] (Neck)[1] (y)"));

    /* Exact adjustment. */
    cinecam_adjust_options opts;
    CHECK(cinecam_adjust_options_default(&opts) == CINECAM_STATUS_OK);
    cinecam_exact_adjustor *adj = NULL;
    CHECK(cinecam_exact_adjustor_new(&opts, &adj) == CINECAM_STATUS_OK && adj != NULL);
    opts.body_sigma_m = -1.0f;
    cinecam_exact_adjustor *bad_adj = NULL;
    CHECK(cinecam_exact_adjustor_new(&opts, &bad_adj) == CINECAM_STATUS_INVALID_ARGUMENT && bad_adj == NULL);
    float adjusted[6];
    cinecam_adjust_report report;
    CHECK(cinecam_exact_adjust(adj, &intr, info.camera, 6, frames, CINECAM_POSE_FLOATS, adjusted, 6, &report) == CINECAM_STATUS_OK);
    CHECK(report.solved == 1 && report.rotsft_after_px <= 1.0f && report.visacc_pct == 100.0f);
    CHECK(report.rotsft_before_px > report.rotsft_after_px);
    CHECK(cinecam_evaluate_composition(&intr, adjusted, 6, frames, CINECAM_POSE_FLOATS, NULL, &comp) == CINECAM_STATUS_OK);
    CHECK(comp.rotsft_px <= 1.0f);
    float away[6] = {0.0f, 1.0f, 50.0f, 0.0f, 0.0f, 0.0f};
    CHECK(cinecam_exact_adjust(adj, &intr, away, 6, frames, CINECAM_POSE_FLOATS, adjusted, 6, NULL) == CINECAM_STATUS_NO_JOINT_ON_FRAME);
    CHECK(cinecam_exact_adjust(NULL, &intr, info.camera, 6, frames, CINECAM_POSE_FLOATS, adjusted, 6, NULL) == CINECAM_STATUS_NULL_POINTER);

    /* Several threads share one adjuster and agree bit for bit with one thread. */
    float *expected = malloc(info.frame_count * 6 * sizeof(float));
    for (size_t t = 0; t < info.frame_count; t++)
        CHECK(cinecam_exact_adjust(adj, &intr, info.camera, 6, frames + t * CINECAM_POSE_FLOATS, CINECAM_POSE_FLOATS,
                                   expected + t * 6, 6, NULL) == CINECAM_STATUS_OK);
    pthread_t threads[4];
    thread_job jobs[4];
    for (int k = 0; k < 4; k++) {
        jobs[k] = (thread_job){adj, &intr, info.camera, frames, info.frame_count, expected, 0};
        CHECK(pthread_create(&threads[k], NULL, adjust_all, &jobs[k]) == 0);
    }
    for (int k = 0; k < 4; k++) {
        pthread_join(threads[k], NULL);
        CHECK(jobs[k].mismatches == 0);
    }

    /* Trajectory to JSON: size query, then fill. */
    float *cams = malloc(info.frame_count * 6 * sizeof(float));
    for (size_t t = 0; t < info.frame_count; t++) memcpy(cams + t * 6, expected, 6 * sizeof(float));
    size_t needed = 0;
    CHECK(cinecam_trajectory_to_json(scene, cams, info.frame_count * 6, NULL, 0, &needed) == CINECAM_STATUS_BUFFER_TOO_SMALL);
    CHECK(needed > 100);
    char *out = malloc(needed + 1);
    size_t written = 0;
    CHECK(cinecam_trajectory_to_json(scene, cams, info.frame_count * 6, out, needed + 1, &written) == CINECAM_STATUS_OK);
    CHECK(written == needed && out[written] == '\0' && strstr(out, "\"cinecam-trajectory\"") != NULL);
    CHECK(cinecam_trajectory_to_json(scene, cams, 6, out, needed + 1, &written) == CINECAM_STATUS_INVALID_LENGTH);

    /* Networks: no trained default may be embedded, and files load through the explicit path. */
    cinecam_generator *gen = NULL;
    cinecam_status dflt = cinecam_generator_new_default(&gen);
    CHECK(dflt == CINECAM_STATUS_OK || dflt == CINECAM_STATUS_NOT_AVAILABLE);
    if (dflt == CINECAM_STATUS_NOT_AVAILABLE) CHECK(message_contains("no trained"));
    cinecam_generator_free(gen);
    gen = NULL;
    CHECK(cinecam_generator_new_from_file(argv[2], &gen) == CINECAM_STATUS_OK && gen != NULL);
    cinecam_adjustor *psi = NULL;
    CHECK(cinecam_adjustor_new_from_file(argv[3], &psi) == CINECAM_STATUS_OK && psi != NULL);
    cinecam_generator *wrong = NULL;
    CHECK(cinecam_generator_new_from_file(argv[3], &wrong) == CINECAM_STATUS_PARSE_ERROR && wrong == NULL);
    CHECK(message_contains("expected \"g\""));
    CHECK(cinecam_generator_new_from_file("/no/such/file", &wrong) == CINECAM_STATUS_INVALID_ARGUMENT);
    CHECK(cinecam_generator_new_from_bytes((const uint8_t *)"xx", 2, &wrong) == CINECAM_STATUS_PARSE_ERROR);
    size_t meta_len = 0;
    CHECK(cinecam_generator_metadata_json(gen, NULL, 0, &meta_len) == CINECAM_STATUS_BUFFER_TOO_SMALL && meta_len > 10);

    float psi_cam[6];
    cinecam_adjust_report psi_report;
    CHECK(cinecam_adjust(psi, &intr, info.camera, 6, frames, CINECAM_POSE_FLOATS, psi_cam, 6, &psi_report) == CINECAM_STATUS_OK);
    CHECK(psi_report.method == CINECAM_ADJUST_METHOD_NETWORK);
    float batch_cams[12], batch_out[12];
    memcpy(batch_cams, info.camera, sizeof(float) * 6);
    memcpy(batch_cams + 6, info.camera, sizeof(float) * 6);
    CHECK(cinecam_adjust_batch(psi, &intr, 2, batch_cams, 12, frames, 2 * CINECAM_POSE_FLOATS, batch_out, 12) == CINECAM_STATUS_OK);
    CHECK(memcmp(batch_out, psi_cam, sizeof psi_cam) == 0);

    size_t T = info.frame_count;
    float *traj = malloc(T * 6 * sizeof(float));
    float *traj2 = malloc(T * 6 * sizeof(float));
    float e = 1.5f;
    CHECK(cinecam_generate(gen, NULL, &intr, frames, T * CINECAM_POSE_FLOATS, &e, 1, info.camera, 6, 42, CINECAM_GENERATE_ADJUST, traj, T * 6) == CINECAM_STATUS_OK);
    CHECK(cinecam_generate(gen, NULL, &intr, frames, T * CINECAM_POSE_FLOATS, &e, 1, info.camera, 6, 42, CINECAM_GENERATE_ADJUST, traj2, T * 6) == CINECAM_STATUS_OK);
    CHECK(memcmp(traj, traj2, T * 6 * sizeof(float)) == 0);
    CHECK(cinecam_generate(gen, psi, &intr, frames, T * CINECAM_POSE_FLOATS, &e, 1, info.camera, 6, 42, CINECAM_GENERATE_ADJUST, traj2, T * 6) == CINECAM_STATUS_OK);
    float bad_e = 0.0f;
    CHECK(cinecam_generate(gen, NULL, &intr, frames, T * CINECAM_POSE_FLOATS, &bad_e, 1, info.camera, 6, 42, 0, traj2, T * 6) == CINECAM_STATUS_INVALID_ARGUMENT);
    CHECK(message_contains("emotion[0]"));
    CHECK(cinecam_generate(gen, NULL, &intr, frames, 0, &e, 1, info.camera, 6, 42, 0, traj2, 0) == CINECAM_STATUS_INVALID_LENGTH);
    CHECK(cinecam_generate(gen, NULL, &intr, frames, T * CINECAM_POSE_FLOATS, &e, 1, info.camera, 6, 42, 0x80, traj2, T * 6) == CINECAM_STATUS_INVALID_ARGUMENT);
    CHECK(cinecam_generate(NULL, NULL, &intr, frames, T * CINECAM_POSE_FLOATS, &e, 1, info.camera, 6, 42, 0, traj2, T * 6) == CINECAM_STATUS_NULL_POINTER);

    /* Batch over two threads equals shot-by-shot generation (seed + k). */
    float *two = malloc(2 * T * CINECAM_POSE_FLOATS * sizeof(float));
    memcpy(two, frames, T * CINECAM_POSE_FLOATS * sizeof(float));
    memcpy(two + T * CINECAM_POSE_FLOATS, frames, T * CINECAM_POSE_FLOATS * sizeof(float));
    float es[2] = {1.5f, 1.5f};
    float *batched = malloc(2 * T * 6 * sizeof(float));
    CHECK(cinecam_generate_batch(gen, NULL, &intr, 2, T, two, 2 * T * CINECAM_POSE_FLOATS, es, 2, batch_cams, 12, 42, CINECAM_GENERATE_ADJUST, 2, batched, 2 * T * 6) == CINECAM_STATUS_OK);
    CHECK(memcmp(batched, traj, T * 6 * sizeof(float)) == 0);
    CHECK(cinecam_generate(gen, NULL, &intr, frames, T * CINECAM_POSE_FLOATS, &e, 1, info.camera, 6, 43, CINECAM_GENERATE_ADJUST, traj2, T * 6) == CINECAM_STATUS_OK);
    CHECK(memcmp(batched + T * 6, traj2, T * 6 * sizeof(float)) == 0);

    /* Streaming equals batch on the same frames and seed (start camera already adjusted). */
    float start[6];
    CHECK(cinecam_exact_adjust(adj, &intr, info.camera, 6, frames, CINECAM_POSE_FLOATS, start, 6, NULL) == CINECAM_STATUS_OK);
    CHECK(cinecam_generate(gen, NULL, &intr, frames, T * CINECAM_POSE_FLOATS, &e, 1, start, 6, 42, 0, traj, T * 6) == CINECAM_STATUS_OK);
    cinecam_stream *stream = NULL;
    CHECK(cinecam_stream_new(gen, start, 6, e, 42, &stream) == CINECAM_STATUS_OK);
    cinecam_generator *gen2 = NULL;
    CHECK(cinecam_generator_new_from_file(argv[2], &gen2) == CINECAM_STATUS_OK);
    cinecam_generator_free(gen); /* streams share the weights: still valid */
    float worst = 0.0f;
    for (size_t t = 0; t < T; t++) {
        float cam[6];
        CHECK(cinecam_stream_push(stream, frames + t * CINECAM_POSE_FLOATS, CINECAM_POSE_FLOATS, cam, 6) == CINECAM_STATUS_OK);
        for (int q = 0; q < 6; q++) worst = fmaxf(worst, fabsf(cam[q] - traj[t * 6 + q]));
    }
    CHECK(worst <= 1e-4f);
    CHECK(cinecam_stream_push(stream, nan_pose, CINECAM_POSE_FLOATS, start, 6) == CINECAM_STATUS_NON_FINITE);
    CHECK(cinecam_stream_reset(stream) == CINECAM_STATUS_OK);
    cinecam_stream_free(stream);
    cinecam_stream_free(NULL);

    /* The reference director on raw arrays, and whole scenes (one segment here) by G and by the director. */
    CHECK(cinecam_direct(&intr, frames, T * CINECAM_POSE_FLOATS, &e, 1, start, 6, 1, 7, traj, T * 6) == CINECAM_STATUS_OK);
    CHECK(cinecam_direct(&intr, frames, T * CINECAM_POSE_FLOATS, &e, 1, start, 6, 1, 7, traj2, T * 6) == CINECAM_STATUS_OK);
    CHECK(memcmp(traj, traj2, T * 6 * sizeof(float)) == 0);
    CHECK(cinecam_direct(&intr, frames, T * CINECAM_POSE_FLOATS, &e, 1, start, 6, 9, 7, traj2, T * 6) == CINECAM_STATUS_INVALID_ARGUMENT);
    CHECK(message_contains("style is 9"));
    CHECK(cinecam_scene_direct(NULL, scene, 0, 3, traj, T * 6) == CINECAM_STATUS_OK);
    CHECK(cinecam_scene_generate(gen2, psi, scene, 3, traj, T * 6) == CINECAM_STATUS_OK);
    CHECK(cinecam_scene_generate(gen2, NULL, scene, 3, traj, 6) == CINECAM_STATUS_INVALID_LENGTH);

    /* BVH bytes to a scene; a malformed file names its line. */
    const char *bvh =
        "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
        " JOINT Spine\n {\n  OFFSET 0 10 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n  End Site\n  {\n   OFFSET 0 10 0\n  }\n }\n}\n"
        "MOTION\nFrames: 1\nFrame Time: 0.0333333\n0 90 0 0 0 0 0 0 0\n";
    cinecam_scene *from_bvh = (cinecam_scene *)0x1;
    CHECK(cinecam_scene_from_bvh((const uint8_t *)bvh, strlen(bvh), 0.0f, &from_bvh) != CINECAM_STATUS_OK);
    CHECK(from_bvh == NULL && message_contains("cinecam_scene_from_bvh"));
    CHECK(cinecam_scene_from_bvh((const uint8_t *)"HIERARCHY\nROOT", 15, 0.0f, &from_bvh) == CINECAM_STATUS_PARSE_ERROR);
    CHECK(message_contains("line"));
    cinecam_adjustor_free(psi);
    cinecam_adjustor_free(NULL);
    cinecam_generator_free(gen2);
    free(two);
    free(batched);
    free(traj);
    free(traj2);

    cinecam_exact_adjustor_free(adj);
    cinecam_exact_adjustor_free(NULL);
    cinecam_scene_free(scene);
    cinecam_scene_free(NULL);
    free(out);
    free(cams);
    free(expected);
    free(frames);
    free(json);
    printf("%d checks, %d failed\n", checks, failures);
    return failures == 0 ? 0 : 1;
}
