# The command-line program tested as a user runs it: exit codes, messages,
# files written whole or not at all.
set(expect ${CMAKE_CURRENT_SOURCE_DIR}/expect.sh)
set(data ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(scenes ${LIONDANCE_SCENES_DIR})
set(out ${CMAKE_CURRENT_BINARY_DIR}/out)
file(MAKE_DIRECTORY ${out})
set(bin $<TARGET_FILE:liondance>)

function(cli_test name code regex)
  add_test(NAME cli.${name} COMMAND ${expect} ${code} ${regex} ${ARGN})
endfunction()

cli_test(help 0 "plan" -- ${bin} --help)
cli_test(no_command 2 "A subcommand is required" -- ${bin})
cli_test(unknown_command 2 "A subcommand is required" -- ${bin} dance)
cli_test(plan_summary 0 "status: found" -- ${bin} plan ${scenes}/default.json)
cli_test(plan_summary_counts 0 "moves: [0-9]+ \\([1-9][0-9]* walks, [1-9][0-9]* jumps, [1-9][0-9]* turns\\)"
         -- ${bin} plan ${scenes}/default.json)
cli_test(plan_file 0 ".*" --present ${out}/default.plan.json --present ${out}/default.svg
         -- ${bin} plan ${scenes}/default.json -o ${out}/default.plan.json --svg ${out}/default.svg)
cli_test(plan_no_path 1 "no_path" --present ${out}/unreachable.plan.json
         -- ${bin} plan ${scenes}/unreachable.json -o ${out}/unreachable.plan.json)
cli_test(plan_gave_up 1 "gave_up after 2 expansions" -- ${bin} plan ${data}/gave_up.json)
cli_test(plan_missing_file 2 "nope.json: cannot open the file for reading" --absent ${out}/missing.plan.json
         -- ${bin} plan ${data}/nope.json -o ${out}/missing.plan.json)
cli_test(plan_malformed 2 "malformed.json: malformed JSON at line 3" --absent ${out}/malformed.plan.json
         -- ${bin} plan ${data}/malformed.json -o ${out}/malformed.plan.json)
cli_test(plan_unknown_key 2 "unknown_key.json: /dancer/leg_lenght: unknown key \"leg_lenght\". did you mean \"leg_length\"\\?"
         --absent ${out}/unknown.plan.json -- ${bin} plan ${data}/unknown_key.json -o ${out}/unknown.plan.json)
cli_test(plan_illegal_start 2 "illegal_start.json: /start: the start configuration is illegal: rule 2 \\(tail behind head\\)"
         --absent ${out}/illegal.plan.json -- ${bin} plan ${data}/illegal_start.json -o ${out}/illegal.plan.json)
cli_test(scene_valid 0 "valid scene \"default\" with 21 poles" -- ${bin} scene ${scenes}/default.json)
cli_test(scene_resolved 0 "\"jump_policy\": \"when_needed\"" -- ${bin} scene --resolved ${scenes}/default.json)
cli_test(scene_bad 2 "unknown_key.json: /dancer/leg_lenght" -- ${bin} scene ${data}/unknown_key.json)

# The same scene twice gives byte-identical plans.
add_test(NAME cli.plan_deterministic
         COMMAND bash -c "set -e; ${bin} plan ${scenes}/grid.json -o ${out}/a.json; ${bin} plan ${scenes}/grid.json -o ${out}/b.json; cmp ${out}/a.json ${out}/b.json")
# The resolved scene is itself a valid scene that plans the same.
add_test(NAME cli.resolved_roundtrip
         COMMAND bash -c "set -e; ${bin} scene --resolved ${scenes}/default.json > ${out}/resolved.json; ${bin} plan ${out}/resolved.json -o ${out}/r.json; ${bin} plan ${scenes}/default.json -o ${out}/d.json; sed 's/\"scene\": \"[^\"]*\"//' ${out}/r.json > ${out}/r2; sed 's/\"scene\": \"[^\"]*\"//' ${out}/d.json > ${out}/d2; cmp ${out}/r2 ${out}/d2")
# Every scene file validates against scenes/scene.schema.json (python3-jsonschema).
find_program(LIONDANCE_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
add_test(NAME cli.schema COMMAND ${LIONDANCE_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_schema.py ${scenes})
# The top view: one circle per pole, goal poles white, every configuration labelled.
add_test(NAME cli.plan_svg
         COMMAND bash -c "set -e; ${bin} plan ${scenes}/default.json -o ${out}/svg.plan.json --svg ${out}/top.svg; ${LIONDANCE_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_svg.py ${out}/top.svg ${out}/svg.plan.json 21")
# `scene` checks the later stages' sections too.
cli_test(scene_bad_render 2 "bad_render.json: /render/camra: unknown key" -- ${bin} scene ${data}/bad_render.json)
cli_test(scene_bad_animation 2 "bad_animation.json: /animation/fps" -- ${bin} scene ${data}/bad_animation.json)
cli_test(scene_resolved_animation 0 "\"walk_phase_duration\": " -- ${bin} scene --resolved ${scenes}/default.json)
# Resolving is a fixed point: a resolved scene resolves to itself, every section included.
add_test(NAME cli.resolved_fixed_point
         COMMAND bash -c "set -e; ${bin} scene --resolved ${scenes}/curve.json > ${out}/fp1.json; ${bin} scene --resolved ${out}/fp1.json > ${out}/fp2.json; cmp ${out}/fp1.json ${out}/fp2.json; grep -q '\"mode\": \"fixed\"' ${out}/fp1.json; grep -q '\"walk_phase_duration\"' ${out}/fp1.json")
# A file that cannot be written is a runtime failure (exit 3) naming it.
cli_test(plan_unwritable 3 "cannot write /nonexistent/dir/p.json: No such file or directory"
         -- ${bin} plan ${scenes}/default.json -o /nonexistent/dir/p.json)
# `cmake --install` gives a program that works with the build and source trees out of reach.
add_test(NAME cli.installed_program_runs_alone
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR})
set_tests_properties(cli.installed_program_runs_alone PROPERTIES TIMEOUT 120)
cli_test(version 0 "^liondance ${PROJECT_VERSION}" -- ${bin} --version)

# `render` as a user runs it. Option errors name the option (no file): the
# regexes start at "error: " so that a "<input>: " or file prefix fails them.
set(tiny ${data}/tiny.json)
set(r ${out}/render_bad)
foreach(case
        "size_too_small|error: --size: width must be 16\\.\\.8192 pixels|--size;10x10"
        "size_malformed|error: --size: must be WIDTHxHEIGHT|--size;big"
        "samples|error: --samples: must be 1, 2, 4, 8 or 16|--samples;3"
        "format|error: --format: must be one of \"png\", \"exr\", \"both\" \\(got \"gif\"\\)|--format;gif"
        "backend|error: --backend: must be one of \"auto\", \"osmesa\", \"egl\" \\(got \"vulkan\"\\)|--backend;vulkan"
        "png_compression|error: --png-compression: must be 0\\.\\.9|--png-compression;12"
        "exr_compression|error: --exr-compression: |--exr-compression;lzw"
        "frames_backwards|error: --frames: |--frames;3:1"
        "device_without_egl|error: --device: selects an EGL device|--backend;osmesa;--device;0")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 name)
  list(GET parts 1 regex)
  list(SUBLIST parts 2 -1 arguments)
  cli_test(render_bad_${name} 2 "${regex}" --absent ${r}/frame_0000.png
           -- ${bin} render ${tiny} --still -o ${r} ${arguments})
endforeach()
cli_test(render_bad_field 2 "tiny_bad_fov.json: /render/camera/fov: unknown key" --absent ${r}/frame_0000.png
         -- ${bin} render ${data}/tiny_bad_fov.json --still -o ${r})
cli_test(render_missing_egl_device 3 "EGL device 99 does not exist"
         -- ${bin} render ${tiny} --still --backend egl --device 99 -o ${out}/render_egl99)
cli_test(render_plans_and_animates 0 "rendered 2 frame\\(s\\) 160x90" --present ${out}/render_pa/lion_0000.png
         --present ${out}/render_pa/lion_0001.png --absent ${out}/render_pa/lion_0002.png
         -- ${bin} render ${scenes}/default.json --size 160x90 --frames 0:1 -o "${out}/render_pa/lion_####.png")
# A folder where the frame should go: exit 3, nothing partial, no temporaries.
add_test(NAME cli.render_unwritable
         COMMAND bash -c "rm -rf ${out}/render_unw && mkdir -p ${out}/render_unw/frame_0000.png/blocker && exec ${expect} 3 'cannot' --absent ${out}/render_unw/frame_0000.exr -- ${bin} render ${tiny} --still --format both -o ${out}/render_unw")
# Each back end says which it is, and a rerun writes the same bytes.
foreach(backend osmesa egl)
  set(d ${out}/render_${backend})
  add_test(NAME cli.render_still_${backend}_reruns_identically
           COMMAND bash -c "set -e; rm -rf ${d}; ${bin} render ${tiny} --still --format both --backend ${backend} -o ${d}/a > ${d}.log; grep -q 'backend: ${backend}' ${d}.log; ${bin} render ${tiny} --still --format both --backend ${backend} -o ${d}/b > /dev/null; cmp ${d}/a/frame_0000.png ${d}/b/frame_0000.png; cmp ${d}/a/frame_0000.exr ${d}/b/frame_0000.exr; ! ls -a ${d}/a ${d}/b | grep -q tmp-")
endforeach()
# The lean process: neither GL nor a back end's library is linked (they are
# opened at run time; libGL ahead of libOSMesa makes GL calls no-ops), and the
# image stack (OpenImageIO and what it brings) is not loaded at all.
add_test(NAME cli.program_links_no_gl_and_no_image_stack COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_links.sh ${bin})
# scripts/clip: frames to a playable MP4 and a GIF preview (skipped without ffmpeg).
add_test(NAME cli.clip COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/clip_test.sh ${bin} ${out}/clip)
set_tests_properties(cli.clip PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)

# Sweeps: `liondance batch` (many variants in one process), scripts/sweep
# (variants under GNU parallel, summary.csv, contact.png) and the same sweep
# as a Slurm job array on a one-node cluster the test starts and stops.
cli_test(batch_malformed 2 "error: .*batch_malformed\\.jsonl:2: /render/sise: unknown key \"sise\". did you mean \"size\"\\?"
         --absent ${out}/batch_malformed/a/result.json
         -- ${bin} batch ${data}/batch_malformed.jsonl ${out}/batch_malformed)
cli_test(batch_only_unknown 2 "error: --only: no variant \"v9\"" -- ${bin} batch ${data}/batch.jsonl ${out}/batch_v9 --only v9)
cli_test(batch_shard_bad 2 "error: --shard: " -- ${bin} batch ${data}/batch.jsonl ${out}/batch_shard --shard 3/2)
cli_test(batch_bad_input_goes_on 0 "v2 bad_input: .*/dancer/leg_lenght: unknown key"
         --present ${out}/batch_goes_on/v2/result.json --present ${out}/batch_goes_on/v3/plan.json
         -- ${bin} batch ${data}/batch.jsonl ${out}/batch_goes_on --only v2,v3)
cli_test(batch_unwritable 3 "cannot create .*batch\\.jsonl/out: Not a directory"
         -- ${bin} batch ${data}/batch.jsonl ${data}/batch.jsonl/out)
add_test(NAME cli.batch COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/batch_test.sh ${bin} ${data} ${out}/batch)
add_test(NAME cli.sweep COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_test.sh ${bin} ${scenes} ${out}/sweep)
set_tests_properties(cli.sweep PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 60)
add_test(NAME cli.sweep_slurm COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh ${bin} ${out}/slurm)
set_tests_properties(cli.sweep_slurm PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
