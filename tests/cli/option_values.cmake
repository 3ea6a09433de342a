# Numeric command-line values (issue 12): every numeric option of every
# subcommand rejects what is not a number in its range, NaN, infinities, a
# sign on an unsigned count and numbers past 2^64 - 1 included, as bad usage
# (exit status 2) naming the option, the rule and the value. Each run would
# be short if the value were wrongly accepted (--frames 1, --only 1000).
set(real_rule "must be a finite number in")
set(whole_rule "must be a whole number in")

# Frame time and duration: floating point.
mote_cli_test(value.run_dt_nan EXIT 2 ARGS run --frames 1 --dt nan
              STDERR "^--dt: must be a finite number in \\[1e-06, 10\\], got nan\nRun with --help")
mote_cli_test(value.run_dt_infinite EXIT 2 ARGS run --frames 1 --dt inf STDERR "--dt: ${real_rule} [^\n]*, got inf")
mote_cli_test(value.run_dt_hex EXIT 2 ARGS run --frames 1 --dt 0x1p-4 STDERR "--dt: ${real_rule} [^\n]*, got 0x1p-4")
mote_cli_test(value.run_seconds_nan EXIT 2 ARGS run --seconds nan
              STDERR "--seconds: must be a finite number in \\[1e-06, 10000000\\], got nan")
mote_cli_test(value.run_seconds_past_double EXIT 2 ARGS run --seconds 1e999 STDERR "--seconds: ${real_rule}[^\n]*got 1e999")
mote_cli_test(value.export_dt_nan EXIT 2 ARGS export -o ${out}/value_dt --frames 1 --dt -nan STDERR "--dt: ${real_rule}")
mote_cli_test(value.run_dt_plus_sign EXIT 0 ARGS run --frames 1 --dt +0.5 --json JSON STDOUT "\"dt\": 0.5,")

# Counts: whole numbers, written in decimal.
mote_cli_test(value.run_seed_negative EXIT 2 ARGS run --frames 1 --seed -1
              STDERR "^--seed: must be a whole number in \\[0, 18446744073709551615\\], got -1\n")
mote_cli_test(value.run_seed_past_64_bits EXIT 2 ARGS run --frames 1 --seed 18446744073709551616
              STDERR "--seed: ${whole_rule} [^\n]*, got 18446744073709551616")
mote_same_hash_test(value.run_seed_largest A "run|--frames|30|--seed|18446744073709551615"
                    B "run|--frames|30|--seed|+018446744073709551615")
mote_cli_test(value.run_frames_decimal EXIT 0 ARGS run --frames 010 --json JSON STDOUT "\"frames\": 10,")
mote_cli_test(value.run_frames_past_64_bits EXIT 2 ARGS run --frames 99999999999999999999
              STDERR "--frames: must be a whole number in \\[1, 100000000\\], got 99999999999999999999")
mote_cli_test(value.run_frames_fraction EXIT 2 ARGS run --frames 1.5 STDERR "--frames: ${whole_rule}")
mote_cli_test(value.run_threads_fraction EXIT 2 ARGS run --frames 1 --threads 1.5 STDERR "--threads: ${whole_rule} \\[0, 256\\]")
mote_cli_test(value.run_iterations_hex EXIT 2 ARGS run --frames 1 --iterations 0x10 STDERR "--iterations: ${whole_rule} \\[1, 64\\]")
mote_cli_test(value.run_every_exponent EXIT 2 ARGS run --frames 1 --export ${out}/value_every --every 1e3
              STDERR "--every: ${whole_rule}")
mote_cli_test(value.export_substeps_negative EXIT 2 ARGS export -o ${out}/value_substeps --frames 1 --substeps -8
              STDERR "--substeps: ${whole_rule} \\[1, 64\\], got -8")

# mote bench: checked before anything is measured.
mote_cli_test(value.bench_budget_nan EXIT 2 ARGS bench testing-grounds --only 1000 --budget-ms nan
              STDERR "--budget-ms: ${real_rule} \\[0.1, 10000\\], got nan")
mote_cli_test(value.bench_time_limit_infinite EXIT 2 ARGS bench testing-grounds --only 1000 --time-limit inf
              STDERR "--time-limit: ${real_rule}")
mote_cli_test(value.bench_only_past_int EXIT 2 ARGS bench testing-grounds --only 4294967297
              STDERR "--only: ${whole_rule} \\[1, 1000\\], got 4294967297")
mote_cli_test(value.bench_copies_negative EXIT 2 ARGS bench emitters --copies -1 STDERR "--copies: ${whole_rule} \\[1, 100000\\]")
mote_cli_test(value.bench_warmup_fraction EXIT 2 ARGS bench emitters --warmup 0.5 STDERR "--warmup: ${whole_rule}")
mote_cli_test(value.bench_depenetration_nan EXIT 2 ARGS bench quality --depenetration nan STDERR "--depenetration: ${real_rule}")
mote_cli_test(value.bench_quality_only_negative EXIT 2 ARGS bench quality --only gauss_seidel:-1:1
              STDERR "--only: must be scheme:iterations:substeps, [^\n]* whole numbers in \\[1, 64\\], got gauss_seidel:-1:1")
mote_cli_test(value.bench_quality_only_scheme EXIT 2 ARGS bench quality --only jacoby:1:1 STDERR "--only: must be scheme")
mote_cli_test(value.bench_threads_zero EXIT 2 ARGS bench scaling --threads 0 STDERR "--threads: ${whole_rule} \\[1, 256\\]")

# mote render: camera and frame values, checked before a context is made.
if(TARGET mote::render)
  mote_cli_test(value.render_yaw_nan EXIT 2 ARGS render --yaw nan STDERR "--yaw: ${real_rule} \\[-360, 360\\], got nan")
  mote_cli_test(value.render_pitch_nan EXIT 2 ARGS render --pitch nan STDERR "--pitch: ${real_rule} \\[-89, 89\\]")
  mote_cli_test(value.render_distance_past_float EXIT 2 ARGS render --distance 1e39 STDERR "--distance: ${real_rule}")
  mote_cli_test(value.render_dt_nan EXIT 2 ARGS render --dt nan STDERR "--dt: ${real_rule}")
  mote_cli_test(value.render_samples_fraction EXIT 2 ARGS render --samples 2.5 STDERR "--samples: ${whole_rule} \\[1, 16\\]")
  mote_cli_test(value.render_frame_negative EXIT 2 ARGS render --frame -1 STDERR "--frame: ${whole_rule} \\[0, 10000000\\]")
  # sscanf's %d wrapped 4294967297 to 1 and took a range far past any render.
  mote_cli_test(value.render_frames_past_int EXIT 2 ARGS render --frames 0:4294967297
                STDERR "--frames must be A:B, whole numbers with 0 <= A <= B <= 10000000, got '0:4294967297'")
  mote_cli_test(value.render_size_past_int EXIT 2 ARGS render --size 4294967297x8
                STDERR "--size must be WxH, whole numbers in \\[1, 16384\\], got '4294967297x8'")
endif()

# --help states each range.
mote_cli_test(value.run_help_ranges EXIT 0 ARGS run --help
              STDOUT "--dt FLOAT:number in \\[1e-06, 10\\].*--seed UINT:whole number in \\[0, 18446744073709551615\\]")
