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
cli_test(plan_body_distance_beyond_reach 2
         "default.json: /dancer/body_distance/1: body_distance max \\(1.6\\) is more than the tail dancer's largest reach.*\\(1.2282929 with arm_length 0.67, 0.0001 allowed over it\\). dancer.arm_length 1.0408 would allow it"
         --absent ${out}/reach.plan.json
         -- ${bin} plan ${scenes}/default.json --set /dancer/body_distance=[0.6,1.6] -o ${out}/reach.plan.json)
cli_test(plan_body_distance_with_longer_arms 0 "status: found"
         -- ${bin} plan ${scenes}/default.json --set /dancer/body_distance=[0.6,1.6] --set /dancer/arm_length=1.0408)
cli_test(scene_valid 0 "valid scene \"default\" with 35 poles" -- ${bin} scene ${scenes}/default.json)
cli_test(scene_resolved 0 "\"jump_policy\": \"when_needed\"" -- ${bin} scene --resolved ${scenes}/default.json)
cli_test(scene_bad 2 "unknown_key.json: /dancer/leg_lenght" -- ${bin} scene ${data}/unknown_key.json)
# The settings listing, from the tables that parse the sections; the READMEs'
# tables are what it prints (scripts/dev/readme_tables.sh rewrites them).
cli_test(scene_settings 0 "render.camera.fov_deg` \\| degrees \\| \\(1, 170\\) \\| 45 \\|"
         -- ${bin} scene --settings render)
cli_test(scene_settings_all 0 "`animation.fps` \\| frames/s" -- ${bin} scene --settings)
cli_test(scene_settings_unknown 2 "--settings: must name dancer, moves, planner, animation or render \\(got \"dancers\"\\)"
         -- ${bin} scene --settings dancers)
cli_test(scene_settings_alone 2 "--settings: lists the settings alone" -- ${bin} scene --resolved --settings)
add_test(NAME cli.readme_settings_tables
         COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/dev/readme_tables.sh --check ${bin})

# plan --search: the ring is where the two searches differ; the plan records
# which search made it (and the override); a search that does not exist is usage.
cli_test(plan_search_fewest 0 "moves: 5 \\(" -- ${bin} plan ${scenes}/ring.json --search fewest_moves)
cli_test(plan_search_summary 0 "search: fewest_moves, [0-9]+ expanded"
         -- ${bin} plan ${scenes}/ring.json --search fewest_moves)
cli_test(plan_search_best_first 0 "moves: 9 \\(" -- ${bin} plan ${scenes}/ring.json)
add_test(NAME cli.plan_search_recorded
         COMMAND bash -c "set -e; ${bin} plan ${scenes}/ring.json --search fewest_moves -o ${out}/fm.plan.json; grep -q '\"kind\": \"fewest_moves\"' ${out}/fm.plan.json; grep -q 'planner/search=' ${out}/fm.plan.json; ${bin} animate ${scenes}/ring.json --set /planner/search=fewest_moves --plan ${out}/fm.plan.json -o ${out}/fm.motion.json")
cli_test(plan_search_unknown 2 "--search: dijkstra not in" -- ${bin} plan ${scenes}/ring.json --search dijkstra)
cli_test(plan_search_bad_field 2 "/planner/search: must be one of \"best_first\", \"fewest_moves\" \\(got \"bfs\"\\)"
         -- ${bin} plan ${scenes}/ring.json --set /planner/search=bfs)
# The routine (issue 22): planned step by step; bad steps are exit 2 naming
# their pointer; a travel or green with no path is exit 1 saying why.
cli_test(plan_routine 0 "routine: 6 of 6 steps planned, 100 bpm" -- ${bin} plan ${data}/routine_lane.json)
cli_test(plan_routine_fewest 0 "routine: 6 of 6 steps planned" -- ${bin} plan ${data}/routine_lane.json --search fewest_moves)
add_test(NAME cli.plan_routine_file
         COMMAND bash -c "set -e; ${bin} plan ${data}/routine_lane.json -o ${out}/routine.plan.json; grep -q '\"format\": \"liondance-plan/1.3\"' ${out}/routine.plan.json; grep -q '\"kind\": \"green\"' ${out}/routine.plan.json; ! grep -q '\"failure\"' ${out}/routine.plan.json")
add_test(NAME cli.plan_routine_resolved_roundtrip
         COMMAND bash -c "set -e; ${bin} scene --resolved ${data}/routine_lane.json > ${out}/routine.resolved.json; ${bin} plan ${out}/routine.resolved.json -o ${out}/rr.json; ${bin} plan ${data}/routine_lane.json -o ${out}/rd.json; sed 's/\"scene\": \"[^\"]*\"//' ${out}/rr.json > ${out}/rr2; sed 's/\"scene\": \"[^\"]*\"//' ${out}/rd.json > ${out}/rd2; cmp ${out}/rr2 ${out}/rd2; ${bin} scene --resolved ${out}/routine.resolved.json | cmp - ${out}/routine.resolved.json")
cli_test(plan_routine_unknown_gesture 2 "routine_lane.json: /routine/steps/0/gesture: unknown gesture \"dance\". expected one of \"bow\", \"shake\""
         --absent ${out}/bad_gesture.plan.json
         -- ${bin} plan ${data}/routine_lane.json --set /routine/steps/0/gesture=dance -o ${out}/bad_gesture.plan.json)
cli_test(plan_routine_green_no_pole 2 "/routine/steps/5/green/pole: pole 99 does not exist: the scene has 24 poles"
         -- ${bin} plan ${data}/routine_lane.json --set /routine/steps/5/green/pole=99)
cli_test(plan_routine_two_greens 2 "/routine/steps/6/green: a routine has one green. /routine/steps/5 is its green"
         -- ${bin} plan ${data}/routine_lane.json "--set=/routine/steps/-={\"green\":{\"pole\":11}}")
cli_test(plan_routine_tempo 2 "/routine/tempo_bpm: must be in \\[40, 240\\] \\(got 300\\)"
         -- ${bin} plan ${data}/routine_lane.json --set /routine/tempo_bpm=300)
cli_test(plan_routine_illegal_to 2 "/routine/steps/4/travel/to: the configuration is illegal: rule 2 \\(tail behind head\\)"
         -- ${bin} plan ${data}/routine_lane.json --set /routine/steps/4/travel/to=[17,16,12,13])
cli_test(plan_routine_no_path 1 "/routine/steps/1 \\(travel head on \\[20, 21\\]\\): from \\[4, 5, 0, 1\\] the closest configuration reached is \\[10, 11, 6, 7\\], 34% of the way"
         --present ${out}/stuck.plan.json --present ${out}/stuck.svg
         -- ${bin} plan ${data}/routine_stuck.json -o ${out}/stuck.plan.json --svg ${out}/stuck.svg)
add_test(NAME cli.plan_routine_no_path_recorded
         COMMAND bash -c "set -e; ${bin} plan ${data}/routine_stuck.json -o ${out}/stuck2.plan.json || test $? -eq 1; grep -q '\"pointer\": \"/routine/steps/1\"' ${out}/stuck2.plan.json; grep -q '\"level_feet\": [1-9]' ${out}/stuck2.plan.json; ${bin} plan ${data}/routine_stuck.json --svg ${out}/stuck2.svg >/dev/null 2>&1 || test $? -eq 1; grep -q 'id=\"closest\"' ${out}/stuck2.svg")
cli_test(plan_routine_no_path_rules 1 "its candidate moves: 0 legal \\(to configurations no closer\\). rejected: .*level feet [1-9]"
         -- ${bin} plan ${data}/routine_stuck.json)
cli_test(plan_routine_green_unreachable 1 "/routine/steps/0 \\(green\\): no pair of poles puts the lion's mouth within 0.5 m of pole 24"
         -- ${bin} plan ${data}/routine_stuck.json "--set=/routine/steps/0={\"green\":{\"pole\":24}}")
cli_test(plan_no_path_says_why 1 "not linked to its goal pole by any steps or jumps: HL, HR, TL, TR"
         -- ${bin} plan ${scenes}/unreachable.json)
# The same scene twice gives byte-identical plans.
add_test(NAME cli.plan_deterministic
         COMMAND bash -c "set -e; ${bin} plan ${scenes}/grid.json -o ${out}/a.json; ${bin} plan ${scenes}/grid.json -o ${out}/b.json; cmp ${out}/a.json ${out}/b.json")
# The resolved scene is itself a valid scene that plans the same.
add_test(NAME cli.resolved_roundtrip
         COMMAND bash -c "set -e; ${bin} scene --resolved ${scenes}/default.json > ${out}/resolved.json; ${bin} plan ${out}/resolved.json -o ${out}/r.json; ${bin} plan ${scenes}/default.json -o ${out}/d.json; sed 's/\"scene\": \"[^\"]*\"//' ${out}/r.json > ${out}/r2; sed 's/\"scene\": \"[^\"]*\"//' ${out}/d.json > ${out}/d2; cmp ${out}/r2 ${out}/d2")
# Every scene file validates against scenes/scene.schema.json (python3-jsonschema).
find_program(LIONDANCE_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
add_test(NAME cli.schema COMMAND ${LIONDANCE_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_schema.py ${scenes})
add_test(NAME cli.routine_schema
         COMMAND ${LIONDANCE_SYSTEM_PYTHON} -c "import json, sys, jsonschema; s = json.load(open(sys.argv[1])); [jsonschema.validate(json.load(open(f)), s, cls=jsonschema.Draft202012Validator) for f in sys.argv[2:]]"
                 ${scenes}/scene.schema.json ${data}/routine_lane.json ${data}/routine_stuck.json)
# The top view: one circle per pole, goal poles white, every configuration labelled.
add_test(NAME cli.plan_svg
         COMMAND bash -c "set -e; ${bin} plan ${scenes}/travel.json -o ${out}/svg.plan.json --svg ${out}/top.svg; ${LIONDANCE_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_svg.py ${out}/top.svg ${out}/svg.plan.json 21")
# A routine's top view is shaded toward where the lion is headed: where a
# found routine ends, a failed travel's goal.
add_test(NAME cli.plan_svg_routine
         COMMAND bash -c "set -e; ${bin} plan ${data}/routine_lane.json -o ${out}/svgr.plan.json --svg ${out}/svgr.svg; ${LIONDANCE_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_svg.py ${out}/svgr.svg ${out}/svgr.plan.json 24; ${bin} plan ${data}/routine_stuck.json -o ${out}/svgs.plan.json --svg ${out}/svgs.svg || test $? -eq 1; ${LIONDANCE_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_svg.py ${out}/svgs.svg ${out}/svgs.plan.json 25")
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
# Errors with a place: a directory, an empty file, a file that is not UTF-8,
# a number too large for a double, each named as such (exit 2, nothing written).
cli_test(scene_is_a_directory 2 "error: .*/data: is a directory, not a file" -- ${bin} scene ${data})
cli_test(plan_scene_is_a_directory 2 "error: .*/data: is a directory, not a file" --absent ${out}/dir.plan.json
         -- ${bin} plan ${data} -o ${out}/dir.plan.json)
cli_test(scene_empty 2 "error: .*/empty\\.json: is empty$" -- ${bin} scene ${data}/empty.json)
cli_test(scene_not_utf8 2 "error: .*/latin1\\.json: is not UTF-8 at byte 13 \\(line 1, column 14: 0xe9\\)"
         -- ${bin} scene ${data}/latin1.json)
cli_test(scene_utf16 2 "error: .*/utf16\\.json: is not UTF-8 at byte 0 .*it starts with a UTF-16 byte order mark"
         -- ${bin} scene ${data}/utf16.json)
cli_test(scene_number_overflow 2 "error: .*/overflow\\.json: /dancer/leg_length: the number 1e999 at line 2, column 27 is too large for a double"
         -- ${bin} scene ${data}/overflow.json)
# An override through a field the scene leaves out starts from its default
# (issue 23): an array as resolved, in every section; impossible paths stay errors.
cli_test(set_defaulted_weights 0 "\"weights\": \\[1.0, 1.0, 1.0, 8.0\\]"
         -- ${bin} scene --resolved --set /planner/weights/3=8)
cli_test(set_defaulted_render 0 "\"target\": \\[0.0, 2.5, 1.25\\]"
         -- ${bin} scene --resolved --set /render/camera/target/2=1.25)
cli_test(set_defaulted_light 0 "\"ambient\": \\[0.5, 0.4, 0.5\\]"
         -- ${bin} scene --resolved --set /render/light/ambient/0=0.5)
cli_test(set_defaulted_animation 0 "\"fps\": 24.0"
         -- ${bin} scene --resolved --set /animation/fps=24)
cli_test(set_defaulted_past_end 2 "--set: /planner/weights/9=1: /planner/weights/9 is past the end of an array of 4"
         -- ${bin} scene --set /planner/weights/9=1)
cli_test(set_generator_rows 0 "valid scene \"grid\" with 72 poles" -- ${bin} scene ${scenes}/grid.json --set /poles/0/rows=9)
add_test(NAME cli.set_defaulted_same_plan
         COMMAND bash -c "set -e; ${bin} plan --set /planner/weights/3=8 -o ${out}/wd_one.plan.json; ${bin} plan --set /planner/weights=[1,1,1,8] -o ${out}/wd_all.plan.json; python3 -c 'import json,sys; a,b=(json.load(open(f)) for f in sys.argv[1:]); assert a.pop(\"overrides\")==[\"/planner/weights/3=8\"], a; b.pop(\"overrides\"); assert a==b' ${out}/wd_one.plan.json ${out}/wd_all.plan.json")
cli_test(set_number_overflow 2 "error: --set: \"/dancer/leg_length=1e999\": the number 1e999 is too large for a double"
         -- ${bin} scene --set /dancer/leg_length=1e999)
cli_test(animate_plan_is_a_directory 2 "error: .*/data: is a directory, not a file" --absent ${out}/dir.motion.json
         -- ${bin} animate --plan ${data} -o ${out}/dir.motion.json)
cli_test(animate_plan_empty 2 "error: .*/empty\\.json: is empty$" --absent ${out}/empty.motion.json
         -- ${bin} animate --plan ${data}/empty.json -o ${out}/empty.motion.json)
cli_test(render_motion_is_a_directory 2 "error: .*/data: is a directory, not a file" --absent ${out}/render_dir/frame_0000.png
         -- ${bin} render --motion ${data} -o ${out}/render_dir)
cli_test(render_motion_not_utf8 2 "error: .*/latin1\\.json: is not UTF-8 at byte 13" --absent ${out}/render_l1/frame_0000.png
         -- ${bin} render --motion ${data}/latin1.json -o ${out}/render_l1)
cli_test(batch_variants_is_a_directory 2 "error: .*/data: is a directory, not a file" -- ${bin} batch ${data} ${out}/batch_dir)

# Faults (faults_test.sh): a full disk (a 200 KiB tmpfs; skipped where mounting
# is refused), stdout on a full device, renders at once into one folder,
# SIGTERM / SIGINT (exit 143 / 130, whole frames, --skip-existing completes).
foreach(case disk_full_frames disk_full_files stdout_full concurrent sigterm sigint second_signal batch_sigterm
             plan_sigterm)
  add_test(NAME cli.faults_${case} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/faults_test.sh ${bin} ${out}/faults ${case})
  set_tests_properties(cli.faults_${case} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
  if(LIONDANCE_SANITIZE)
    # Many renders while other tests load both cores, as the pipeline tests above.
    set_tests_properties(cli.faults_${case} PROPERTIES ENVIRONMENT
                         "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
  endif()
endforeach()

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
# Assets stay in their folder (offscreen/README.md): make_asset_cases.py
# writes a scene folder whose meshes' URIs escape it in every way, with a
# decoy where ../../../../etc/passwd lands that holds valid mesh data (main
# before the rule rendered it, exit 0), and scenes whose render.assets point
# outside their folder. Each refusal names the asset, the field and the URI.
set(ac ${out}/asset_cases)
set(acs ${ac}/scenes/a/b/c/d)
add_test(NAME cli.asset_cases_make COMMAND ${LIONDANCE_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/make_asset_cases.py ${ac})
set_tests_properties(cli.asset_cases_make PROPERTIES FIXTURES_SETUP asset_cases)
set(asset_tests "")
foreach(case
        "passwd|passwd\\.glb: /buffers/0/uri: \"\\.\\./\\.\\./\\.\\./\\.\\./etc/passwd\": resolves to .*/scenes/etc/passwd, outside the asset's folder"
        "symlink|symlink\\.glb: /buffers/0/uri: \"link/tri\\.bin\": resolves to .*/outside/tri\\.bin, outside the asset's folder"
        "absolute|absolute\\.glb: /buffers/0/uri: \"/.*/outside/tri\\.bin\": an absolute path"
        "http|http\\.glb: /buffers/0/uri: \"http://example\\.com/tri\\.bin\": only data: URIs and relative paths"
        "byte_length|byte_length\\.glb: /buffers/0/byteLength: declares 1000000000000 bytes"
        "image_size|image_size\\.glb: /images/0: the image is 100000x100000 pixels, more than the cap"
        "image_escape|image_escape\\.glb: /images/0/uri: \"\\.\\./\\.\\./\\.\\./\\.\\./etc/passwd\": resolves to")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 name)
  list(GET parts 1 regex)
  cli_test(render_asset_${name} 2 "${regex}" --absent ${ac}/out_${name}/frame_0000.png
           --absent ${ac}/out_${name}/render.json -- ${bin} render ${acs}/${name}.json --still -o ${ac}/out_${name})
  list(APPEND asset_tests cli.render_asset_${name})
endforeach()
# Inside the folder: a buffer file and a PNG texture beside the mesh render.
cli_test(render_asset_inside 0 "rendered 1 frame" --present ${ac}/out_inside/frame_0000.png
         -- ${bin} render ${acs}/inside.json --still -o ${ac}/out_inside)
# The scene's own asset paths: outside its folder is refused, naming the
# field; --assets-root names a folder that may hold them.
cli_test(render_scene_asset_outside 2 "scene_outside\\.json: /render/assets/pole: \"\\.\\./\\.\\./\\.\\./\\.\\./\\.\\./outside/pole\\.glb\" resolves to .*/outside/pole\\.glb, outside the scene's folder .*. name a folder that holds it with --assets-root"
         --absent ${ac}/out_so/frame_0000.png -- ${bin} render ${acs}/scene_outside.json --still -o ${ac}/out_so)
cli_test(render_scene_asset_link 2 "scene_link\\.json: /render/assets/pole: \"link/pole\\.glb\" resolves to .*/outside/pole\\.glb"
         --absent ${ac}/out_sl/frame_0000.png -- ${bin} render ${acs}/scene_link.json --still -o ${ac}/out_sl)
cli_test(render_scene_asset_absolute 2 "scene_absolute\\.json: /render/assets/pole: .* outside the scene's folder"
         --absent ${ac}/out_sa/frame_0000.png -- ${bin} render ${acs}/scene_absolute.json --still -o ${ac}/out_sa)
cli_test(render_scene_asset_other_root 2 "/render/assets/pole: .* and outside every folder of --assets-root \\(.*/scenes\\)"
         --absent ${ac}/out_sr/frame_0000.png
         -- ${bin} render ${acs}/scene_outside.json --still -o ${ac}/out_sr --assets-root ${ac}/scenes)
cli_test(render_scene_asset_root_missing 2 "error: --assets-root: \".*/nowhere\" is not a folder"
         -- ${bin} render ${acs}/scene_outside.json --still -o ${ac}/out_sm --assets-root ${ac}/nowhere)
foreach(scene scene_outside scene_link scene_absolute)
  cli_test(render_${scene}_with_root 0 "rendered 1 frame" --present ${ac}/out_${scene}_root/frame_0000.png
           -- ${bin} render ${acs}/${scene}.json --still -o ${ac}/out_${scene}_root --assets-root ${ac}/scenes
              --assets-root ${ac}/outside)
  list(APPEND asset_tests cli.render_${scene}_with_root)
endforeach()
# render.assets.body_material dresses the cloth body (here in the red of
# inside.glb's material): the frame differs from the default body's; set
# from the command line, the path is the scene's and is confined like one.
add_test(NAME cli.render_body_material
         COMMAND bash -c "set -e; ${bin} render ${scenes}/default.json --frames 0 --size 160x90 -q -o ${ac}/body_default; ${bin} render ${scenes}/default.json --set /render/assets/body_material=${acs}/inside.glb --assets-root ${ac}/scenes --frames 0 --size 160x90 -q -o ${ac}/body_red; test -s ${ac}/body_red/frame_0000.png; ! cmp -s ${ac}/body_default/frame_0000.png ${ac}/body_red/frame_0000.png")
cli_test(render_body_material_confined 2 "/render/assets/body_material: \".*/inside\\.glb\" resolves to .*, outside the scene's folder"
         -- ${bin} render ${scenes}/default.json --set /render/assets/body_material=${acs}/inside.glb --frames 0 -o ${ac}/body_refused)
list(APPEND asset_tests cli.render_body_material cli.render_body_material_confined)
# `animate --glb` exports the meshes render would draw: the shipped head
# (every triangle of lion_head.glb, its jaw and eyelids on hinge nodes),
# poles and floor tiles, or
# the scene's own render.assets.lion_head (here inside.glb: one textured
# triangle, its PNG embedded), confined as render confines it; a bad asset is
# exit 2 naming it, and neither the motion nor the .glb is written.
set(check_glb "${LIONDANCE_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_glb.py")
add_test(NAME cli.animate_glb_shipped_head
         COMMAND bash -c "set -e; ${bin} animate ${scenes}/default.json -o ${ac}/glb_default.json --glb ${ac}/glb_default.glb; ${check_glb} ${ac}/glb_default.glb lion_head ${scenes}/assets/lion_head.glb --images 0; for hinge in jaw eyelid_left eyelid_right; do ${check_glb} ${ac}/glb_default.glb lion_head.\${hinge}_hinge ${scenes}/assets/lion_head.glb:lion_head.\${hinge}; done; ${check_glb} ${ac}/glb_default.glb pole.0 ${scenes}/assets/pole.glb; ${check_glb} ${ac}/glb_default.glb ground.0 ${scenes}/assets/ground.glb")
add_test(NAME cli.animate_glb_scene_head
         COMMAND bash -c "set -e; ${bin} animate ${scenes}/default.json --set /render/assets/lion_head=${acs}/inside.glb --assets-root ${ac}/scenes -o ${ac}/glb_own.json --glb ${ac}/glb_own.glb; ${check_glb} ${ac}/glb_own.glb lion_head 1 --images 1 --no-node lion_head.jaw_hinge --no-node lion_head.eyelid_left_hinge")
cli_test(animate_glb_head_confined 2 "/render/assets/lion_head: \".*/inside\\.glb\" resolves to .*, outside the scene's folder"
         --absent ${ac}/glb_refused.json --absent ${ac}/glb_refused.glb
         -- ${bin} animate ${scenes}/default.json --set /render/assets/lion_head=${acs}/inside.glb -o ${ac}/glb_refused.json --glb ${ac}/glb_refused.glb)
cli_test(animate_glb_bad_asset 2 "passwd\\.glb: /buffers/0/uri: \"\\.\\./\\.\\./\\.\\./\\.\\./etc/passwd\": resolves to .*, outside the asset's folder"
         --absent ${ac}/glb_bad.json --absent ${ac}/glb_bad.glb
         -- ${bin} animate ${scenes}/default.json --set /render/assets/pole=${acs}/passwd.glb --assets-root ${ac}/scenes -o ${ac}/glb_bad.json --glb ${ac}/glb_bad.glb)
cli_test(animate_glb_root_missing 2 "error: --assets-root: \".*/nowhere\" is not a folder"
         --absent ${ac}/glb_nr.json -- ${bin} animate ${scenes}/default.json --assets-root ${ac}/nowhere -o ${ac}/glb_nr.json --glb ${ac}/glb_nr.glb)
# The export with the scene's textured head (its PNG embedded) passes the
# Khronos validator too.
add_test(NAME cli.animate_glb_scene_head_validates
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/animator/validate_glb.sh ${bin} ${scenes}/default.json ${ac}/glb_validate
                 --set /render/assets/lion_head=${acs}/inside.glb --assets-root ${ac}/scenes)
cli_test(animate_assets_root_needs_glb 2 "--assets-root requires --glb"
         --absent ${ac}/glb_ng.json -- ${bin} animate ${scenes}/default.json --assets-root ${ac}/scenes -o ${ac}/glb_ng.json)
list(APPEND asset_tests cli.animate_assets_root_needs_glb cli.animate_glb_shipped_head cli.animate_glb_scene_head cli.animate_glb_scene_head_validates
     cli.animate_glb_head_confined cli.animate_glb_bad_asset cli.animate_glb_root_missing)
set_tests_properties(${asset_tests} cli.render_asset_inside cli.render_scene_asset_outside cli.render_scene_asset_link
                     cli.render_scene_asset_absolute cli.render_scene_asset_other_root cli.render_scene_asset_root_missing
                     PROPERTIES FIXTURES_REQUIRED asset_cases)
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

# The pipeline: frame specs, shards, resume, progress, camera presets, --set, the built-in scene.
cli_test(render_frames_bad_step 2 "error: --frames: \"5-1x0\": the step must be at least 1"
         -- ${bin} render --frames 5-1x0 -o ${out}/frames_bad)
cli_test(render_frames_past_the_end 2 "error: --frames: \"0-4000\": frame 4000 is past the last frame \\([0-9]+\\)"
         -- ${bin} render --frames 0-4000 -o ${out}/frames_bad)
cli_test(render_frames_interleave 2 "OpenCue's interleave A-B:N is not supported"
         -- ${bin} render --frames 0-10:2 -o ${out}/frames_bad)
cli_test(render_frames_grammar 0 "rendered 3 frame" --present ${out}/frames_good/frame_0000.png
         --present ${out}/frames_good/frame_0010.png --present ${out}/frames_good/frame_0020.png
         --absent ${out}/frames_good/frame_0001.png
         -- ${bin} render --frames 0-20x10 --size 32x18 --samples 1 -q -o ${out}/frames_good)
cli_test(render_camera_bad 2 "error: --camera: must be one of \"fixed\", \"follow\", \"orbit\", \"side\", \"front\", \"top\" \\(got \"crane\"\\)"
         -- ${bin} render --camera crane -o ${out}/camera_bad)
cli_test(render_shard_bad 2 "error: --shard: shard 3 does not exist among 3"
         -- ${bin} render --shard 3/3 -o ${out}/shard_bad)
cli_test(render_set_bad 2 "error: \\(built-in\\) default.json: /render/widht: unknown key \"widht\". did you mean \"width\""
         -- ${bin} render --set /render/widht=64 -o ${out}/set_bad)
foreach(case shards shard_auto resume progress camera)
  add_test(NAME cli.render_${case}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/render_pipeline_test.sh ${bin} ${out}/pipeline ${case})
  set_tests_properties(cli.render_${case} PROPERTIES TIMEOUT 300)
  if(LIONDANCE_SANITIZE)
    # These run dozens of renders while other tests load both cores; under
    # that load LeakSanitizer's own tracer crashed at exit, twice in a row,
    # in cli.render_resume ("Tracer caught signal 11"), never on its own.
    # ASan and UBSan stay on here; leaks of the render path are checked by
    # the render-job tests and the other command-line tests.
    set_tests_properties(cli.render_${case} PROPERTIES ENVIRONMENT
                         "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
  endif()
endforeach()
add_test(NAME cli.scene_default_is_the_file
         COMMAND bash -c "set -e; ${bin} scene --default > ${out}/default_printed.json; cmp ${out}/default_printed.json ${scenes}/default.json")
cli_test(scene_without_file 0 "\\(built-in\\) default.json: valid scene \"default\" with 35 poles" -- ${bin} scene)
add_test(NAME cli.plan_records_overrides
         COMMAND bash -c "set -e; ${bin} plan --set /moves/jumps=false --set /name=nojumps -o ${out}/ov.plan.json || test $? -eq 1; grep -q '\"/moves/jumps=false\"' ${out}/ov.plan.json; grep -q '\"scene\": \"nojumps\"' ${out}/ov.plan.json; grep -q '\"program\": \"liondance ' ${out}/ov.plan.json")

# `compare` as a user runs it: images made by make_compare_images.sh (oiiotool)
# in a fixture. Exit codes are compare's own: 0 pass, 1 warn, 2 fail, 3 sizes
# or channels differ, 4 missing or unreadable, 5 usage.
set(images ${out}/compare_images)
add_test(NAME cli.compare_make_images COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/make_compare_images.sh ${images})
set_tests_properties(cli.compare_make_images PROPERTIES FIXTURES_SETUP compare_images)
set(compare_tests "")
function(compare_test name code regex)
  cli_test(compare_${name} ${code} ${regex} -- ${bin} compare ${ARGN})
  set(compare_tests ${compare_tests} cli.compare_${name} PARENT_SCOPE)
endfunction()
compare_test(identical 0 "PASS  a\\.png" ${images}/a.png ${images}/same.png)
# One pixel one step (1/255 = 0.0039) brighter.
compare_test(tiny_under_warn 0 "compared 1 pair: 1 pass: PASS \\(exit 0\\)"
             --fail 0.01 --warn 0.005 ${images}/a.png ${images}/tiny.png)
compare_test(tiny_warns_within_failpercent 1 "WARN  a\\.png"
             --failpercent 1 ${images}/a.png ${images}/tiny.png)
compare_test(tiny_fails_by_default 2 "1 pixel \\(0\\.0244141%\\) over --fail 1e-06" ${images}/a.png ${images}/tiny.png)
compare_test(hardfail_beats_failpercent 2 "FAIL  a\\.png" --failpercent 1 --hardfail 0.5 ${images}/a.png ${images}/spot.png)
# The red pixel at (10, 20): R differs by 127/255, G and B by 128/255; PSNR = 20 log10(1 / RMS).
compare_test(spot_max_error 2 "max error  = 0\\.501961 at \\(10, 20, G\\)" ${images}/a.png ${images}/spot.png)
compare_test(spot_psnr 2 "PSNR       = 42\\.1328 dB" ${images}/a.png ${images}/spot.png)
compare_test(spot_mean_rms 2 "RMS error  = 0\\.00782277" ${images}/a.png ${images}/spot.png)
compare_test(size_mismatch 3 "a\\.png is 64x64 with 3 channels, .*small\\.png is 32x32 with 3 channels"
             ${images}/a.png ${images}/small.png)
compare_test(channel_mismatch 3 "MISMATCH  a\\.png: .*rgba\\.png is 64x64 with 4 channels"
             ${images}/a.png ${images}/rgba.png)
compare_test(missing_image 4 "MISSING  a\\.png: .*nope\\.png: no such file" ${images}/a.png ${images}/nope.png)
compare_test(truncated_png 4 "UNREADABLE  noise\\.png: .*truncated\\.png: cannot read the image: truncated PNG"
             ${images}/noise.png ${images}/truncated.png)
compare_test(not_an_image 4 "make_compare_images\\.sh: cannot read the image"
             ${images}/a.png ${CMAKE_CURRENT_SOURCE_DIR}/make_compare_images.sh)
compare_test(folders_empty 4 "no \\*\\.png or \\*\\.exr in " ${images}/empty ${images}/empty)
compare_test(folders_pass 0 "compared 4 pairs: 4 pass: PASS \\(exit 0\\)" ${images}/A ${images}/A_copy)
compare_test(folders_missing_frame 4 "MISSING  frame_0002\\.png: .*B/frame_0002\\.png: no such file"
             ${images}/A ${images}/B)
compare_test(folders_worst_wins 4 "compared 4 pairs: 2 pass, 1 fail, 1 missing: MISSING \\(exit 4\\)"
             ${images}/A ${images}/B)
compare_test(patterns 2 "compared 2 pairs: 1 pass, 1 fail: FAIL \\(exit 2\\)"
             "${images}/P/lion_####.png" "${images}/Q/shot_####.png")
compare_test(patterns_nothing_matches 4 "no files match .*none_####\\.png or .*none_####\\.png"
             "${images}/P/none_####.png" "${images}/Q/none_####.png")
compare_test(usage_one_operand 5 "B is required" ${images}/a.png)
compare_test(usage_bad_number 5 "--fail" --fail lots ${images}/a.png ${images}/same.png)
compare_test(usage_percent 5 "error: --failpercent: must be a percentage 0\\.\\.100" --failpercent 120
             ${images}/a.png ${images}/same.png)
compare_test(usage_folder_against_file 5 "error: B: must be a folder too" ${images}/A ${images}/a.png)
compare_test(usage_pattern_against_file 5 "error: B: must be a frame pattern too"
             "${images}/P/lion_####.png" ${images}/a.png)
compare_test(usage_diff_extension 5 "error: --diff: for two images, must be a file ending in \\.png or \\.exr"
             --diff ${out}/diff.txt ${images}/a.png ${images}/same.png)
cli_test(compare_diff_written 2 "diff: .*spot_diff\\.png" --present ${out}/spot_diff.png
         -- ${bin} compare --diff ${out}/spot_diff.png ${images}/a.png ${images}/spot.png)
list(APPEND compare_tests cli.compare_diff_written)
compare_test(json_unwritable 6 "cannot write /nonexistent/dir/r\\.json" --json /nonexistent/dir/r.json
             ${images}/a.png ${images}/same.png)
compare_test(help 0 "Exit codes: 0 pass, 1 warn, 2 fail" --help)
cli_test(compare_helper_direct 2 "FAIL  a\\.png" -- $<TARGET_FILE:liondance-compare> ${images}/a.png ${images}/spot.png)
# Heat maps (size, pixels), JSON reports (verdicts), a program without its helper (exit 3).
add_test(NAME cli.compare_flow COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/compare_flow.sh ${bin} ${images}
                                       ${out}/compare_flow)
add_test(NAME cli.compare_installed COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/compare_installed.sh ${PROJECT_BINARY_DIR}
                                            ${images})
set_tests_properties(${compare_tests} cli.compare_helper_direct cli.compare_flow cli.compare_installed
                     PROPERTIES FIXTURES_REQUIRED compare_images)
set_tests_properties(cli.compare_installed PROPERTIES TIMEOUT 120)

# Golden frames: the default scene planned, animated and rendered (frames 0,
# 60, 120 at 320x180, OSMesa) against tests/reference/golden through
# `liondance compare`; thresholds in tests/reference/manifest.json, explained in
# golden_test.sh. A failing run leaves actual frames and heat maps in
# ${out}/golden; tests/reference/accept.sh golden accepts reviewed frames.
add_test(NAME golden.default_scene_frames
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/reference/golden_test.sh ${bin} ${out}/golden)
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
add_test(NAME cli.sweep_cells COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_cells_test.sh ${bin} ${scenes} ${out}/sweep_cells)
set_tests_properties(cli.sweep PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 60)
set_tests_properties(cli.sweep_cells PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 90)
add_test(NAME cli.sweep_slurm COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh ${bin} ${out}/slurm)
set_tests_properties(cli.sweep_slurm PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)

# Under the sanitizers, every command-line render test (cli.render_*) runs
# without LeakSanitizer: its tracer crashes at the exit of a process whose
# llvmpipe threads are winding down ("Tracer caught signal 11",
# cli.render_resume twice and cli.render_body_material once, only with both
# cores loaded, never alone). ASan and UBSan stay on. Tests that set their
# own environment above keep it.
if(LIONDANCE_SANITIZE)
  get_property(cli_tests DIRECTORY PROPERTY TESTS)
  foreach(test_name IN LISTS cli_tests)
    get_test_property(${test_name} ENVIRONMENT environment)
    if(NOT environment AND test_name MATCHES "^cli\\.render_")
      set_tests_properties(${test_name} PROPERTIES ENVIRONMENT
                           "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
    endif()
  endforeach()
endif()
