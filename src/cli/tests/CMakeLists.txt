# CTest cases driving the quatregion binary. Each case runs run_case.sh, which checks the
# exit status, stdout and stderr (see its header for the checks). Reference data in data/
# comes from scipy (make_reference.py). Labels: cli (all), cli-bad (bad inputs).
set(Q "$<TARGET_FILE:quatregion_cli>")
set(RUN "${CMAKE_CURRENT_SOURCE_DIR}/run_case.sh")
set(D "${CMAKE_CURRENT_SOURCE_DIR}/data")

function(cli_case name)
  add_test(NAME cli.${name} COMMAND sh "${RUN}" ${ARGN})
  set_tests_properties(cli.${name} PROPERTIES LABELS cli TIMEOUT 120)
endfunction()
# A bad input: exit status 2, a message on stderr matching RE; further checks may follow.
function(cli_bad name re)
  add_test(NAME cli.bad.${name} COMMAND sh "${RUN}" --rc 2 --stderr "${re}" ${ARGN})
  set_tests_properties(cli.bad.${name} PROPERTIES LABELS "cli;cli-bad" TIMEOUT 120)
endfunction()

# --- version and help -------------------------------------------------------------------------
cli_case(version --stdout-is "${PROJECT_VERSION}" --stderr-empty -- ${Q} --version)
cli_case(help --stdout "quat2euler" --stdout "Example" --stderr-empty -- ${Q} --help)
cli_case(help_all --stdout "matrix2quat" --stdout "--scalar-last" --stdout "--normalize"
         --stderr-empty -- ${Q} --help-all)
foreach(cmd quat2euler euler2quat euler2euler quat2matrix matrix2quat)
  cli_case(help_${cmd} --stdout "Example" --stdout "quatregion ${cmd}" --stdout "--format"
           --stderr-empty -- ${Q} ${cmd} --help)
endforeach()

# --- conversions against scipy ----------------------------------------------------------------
foreach(seq ZYX xyz ZXZ yzy)
  cli_case(ref_quat2euler_${seq} --compare "${D}/quat2euler_${seq}.csv" 1e-9 --angles --stderr-empty
           -- ${Q} quat2euler --seq ${seq} --input "${D}/quats.csv")
endforeach()
foreach(seq ZYX zyx XZY)
  cli_case(ref_euler2quat_${seq} --compare "${D}/euler2quat_${seq}.csv" 1e-12 --stderr-empty
           -- ${Q} euler2quat --seq ${seq} --input "${D}/angles.csv")
endforeach()
cli_case(ref_euler2euler --compare "${D}/euler2euler_ZYX_zxz.csv" 1e-9 --angles
         -- ${Q} euler2euler --from ZYX --to zxz --input "${D}/angles.csv")
cli_case(ref_quat2matrix --compare "${D}/quat2matrix.csv" 1e-12
         -- ${Q} quat2matrix --input "${D}/quats.csv")
cli_case(ref_matrix2quat --compare "${D}/matrix2quat.csv" 1e-12
         -- ${Q} matrix2quat --input "${D}/quat2matrix.csv")
cli_case(ref_quat2euler_stdin --compare "${D}/quat2euler_ZYX.csv" 1e-9 --angles
         --stdin "${D}/quats.csv" -- ${Q} quat2euler --seq ZYX)
cli_case(ref_quat2euler_input_dash --compare "${D}/quat2euler_ZYX.csv" 1e-9 --angles
         --stdin "${D}/quats.csv" -- ${Q} quat2euler --seq ZYX --input -)
cli_case(ref_scalar_last --compare "${D}/quat2euler_ZYX.csv" 1e-9 --angles
         --stdin-cmd "awk -F, '/^#/ {next} {print $2\",\"$3\",\"$4\",\"$1}' '${D}/quats.csv'"
         -- ${Q} quat2euler --seq ZYX --scalar-last)

# --- each command in each format (command-line values) ---------------------------------------
cli_case(text_quat2euler --stdout "^convention  ZYX  intrinsic" --stdout "^angle 1 +45° +about Z$"
         --stdout "^status +regular" --stderr-empty
         -- ${Q} quat2euler --seq ZYX 0.9238795325112867 0 0 0.3826834323650898)
cli_case(csv_quat2euler --stdout [=[^(45|45\.00000000000001|44\.99999999999999),0,0$]=] -- ${Q} quat2euler --seq ZYX --format csv 0.9238795325112867 0 0 0.3826834323650898)
cli_case(json_quat2euler --stdout [=[^\{"sequence":"ZYX","angles":\[(45|45\.00000000000001|44\.99999999999999),0,0\],"unit":"deg","status":"regular","distance":1\.57]=]
         -- ${Q} quat2euler --seq ZYX --format json 0.9238795325112867 0 0 0.3826834323650898)
cli_case(text_euler2quat --stdout "^quaternion" --stdout "^  w  0.707106781187$" --stdout "^  z  0.707106781187$"
         -- ${Q} euler2quat --seq ZYX 90 0 0)
cli_case(csv_euler2quat --stdout [=[^0\.7071067811865[0-9]*,0,0,0\.7071067811865[0-9]*$]=]
         -- ${Q} euler2quat --seq ZYX --format csv 90 0 0)
cli_case(json_euler2quat --stdout [=[^\{"w":0\.707[0-9]*,"x":0,"y":0,"z":0\.707[0-9]*\}$]=]
         -- ${Q} euler2quat --seq ZYX --format json 90 0 0)
cli_case(text_euler2euler --stdout "^convention  xyz  extrinsic" --stdout "^angle 3 +30° +about z$"
         -- ${Q} euler2euler --from ZYX --to xyz 30 20 10)
cli_case(csv_euler2euler_status --stdout [=[^(10|9\.99999999999999[0-9]*),(20|19\.9999999999999[0-9]*),30(\.00000000000000[0-9]*)?,regular$]=]
         -- ${Q} euler2euler --from ZYX --to xyz --format csv --status 30 20 10)
cli_case(json_euler2euler --stdout [=["sequence":"zxz".*"status":"regular"]=]
         -- ${Q} euler2euler --from ZYX --to zxz --format json 30 20 10)
cli_case(text_quat2matrix --stdout [=[^matrix  \[ 0  -1  0 \]$]=] --stdout [=[^        \[ 1   0  0 \]$]=]
         -- ${Q} quat2matrix 1 0 0 1)
cli_case(csv_quat2matrix --stdout-is "0,-1,0,1,0,0,0,0,1" -- ${Q} quat2matrix --format csv 1 0 0 1)
cli_case(json_quat2matrix --stdout-is [=[{"matrix":[[0,-1,0],[1,0,0],[0,0,1]]}]=]
         -- ${Q} quat2matrix --format json 1 0 0 1)
cli_case(text_matrix2quat --stdout "^  w  0.707106781187$" -- ${Q} matrix2quat 0 -1 0 1 0 0 0 0 1)
cli_case(csv_matrix2quat --stdout [=[^0\.7071067811865[0-9]*,0,0,0\.7071067811865[0-9]*$]=]
         -- ${Q} matrix2quat --format csv 0 -1 0 1 0 0 0 0 1)
cli_case(json_matrix2quat_scalar_last --stdout [=[^\{"x":0,"y":0,"z":0\.707[0-9]*,"w":0\.707[0-9]*\}$]=]
         -- ${Q} matrix2quat --format json --scalar-last 0 -1 0 1 0 0 0 0 1)
cli_case(values_one_argument --stdout [=[^(45|45\.00000000000001|44\.99999999999999),0,0$]=]
         -- ${Q} quat2euler --seq ZYX --format csv "0.9238795325112867,0,0,0.3826834323650898")
cli_case(negative_values --stdout-is "-90,0,0" -- ${Q} euler2euler --from ZYX --to ZYX --format csv -90 0 0)
cli_case(negative_forms --stdout-is "1,0,0,0" -- ${Q} euler2quat --seq ZYX --format csv -.0 -0e1 -0)
cli_case(double_dash_values --stdout-is "-90,0,0" -- ${Q} euler2euler --from ZYX --to ZYX --format csv -- -90 0 -.0)

# --- ranges, units, singularities --------------------------------------------------------------
cli_case(range_180_not_minus_180 --stdout-is "180,0,0" -- ${Q} quat2euler --seq ZYX --format csv 0 0 0 1)
cli_case(range_180_rad --stdout-is "3.141592653589793,0,0" -- ${Q} quat2euler --seq ZYX --rad --format csv 0 0 0 1)
cli_case(range_minus_180_input --stdout-is "180,0,0" -- ${Q} euler2euler --from ZYX --to ZYX --format csv -180 0 0)
cli_case(range_proper_middle --stdout [=[^-?[0-9.e-]+,180,0,singular$]=]
         -- ${Q} quat2euler --seq ZXZ --format csv --status 0 1 0 0)
cli_case(rad_input --stdout [=[^6\.12[0-9]*e-17,0,0,1$]=] -- ${Q} euler2quat --seq ZYX --rad --format csv 3.141592653589793 0 0)
cli_case(singular_text --stdout "gimbal lock: middle angle 90° ± 0 rad" --stdout "third angle set to 0"
         -- ${Q} quat2euler --seq ZYX 0.7071067811865476 0 0.7071067811865476 0)
cli_case(singular_csv --stdout "^0,90,0,singular$"
         -- ${Q} quat2euler --seq ZYX --format csv --status 0.7071067811865476 0 0.7071067811865476 0)
cli_case(near_singular_text --stdout "near gimbal lock: middle angle 90°" --stdout "ill-conditioned"
         -- ${Q} euler2euler --from ZYX --to ZYX 10 89.99999 20)
cli_case(near_singular_json --stdout [=["status":"near_singular","distance":1\.7]=]
         -- ${Q} euler2euler --from ZYX --to ZYX --format json 10 89.99999 20)
cli_case(non_unit_quaternion --stdout [=[^(45|45\.00000000000001|44\.99999999999999),0,0$]=] -- ${Q} quat2euler --seq ZYX --format csv 9.238795325112867 0 0 3.826834323650898)
cli_case(normalize_matrix --stdout [=[^0\.707[0-9]*,0,0,0\.707[0-9]*$]=]
         -- ${Q} matrix2quat --normalize --format csv 0 -1.001 0 1 0 0 0 0 1)
cli_case(normalize_huge_matrix --stdout [=[^0\.707[0-9]*,0,0,0\.707[0-9]*$]=]
         -- ${Q} matrix2quat --normalize --format csv 0 -1e300 0 1e300 0 0 0 0 1e300)
cli_case(scaled_quaternion_huge --stdout-is "0,-1,0,1,0,0,0,0,1" -- ${Q} quat2matrix --format csv 1e300 0 0 1e300)
cli_case(scaled_quaternion_tiny --stdout [=[^(45|45\.0000000000000[0-9]*|44\.9999999999999[0-9]*),0,0$]=]
         -- ${Q} quat2euler --seq ZYX --format csv 9.238795325112867e-300 0 0 3.826834323650898e-300)
cli_case(number_forms --stdout-is "1,0,0,0" -- ${Q} euler2quat --seq ZYX --format csv +0 -0.0 0e5)

# --- stream mode -------------------------------------------------------------------------------
cli_case(stream_crlf --stdout-is [[0,0,0\n0,0,0]] --stdin-printf [[1,0,0,0\r\n1 0 0 0\r\n]] -- ${Q} quat2euler --seq ZYX)
cli_case(stream_bom --stdout-is "0,0,0" --stdin-printf [[\357\273\2771,0,0,0\n]] -- ${Q} quat2euler --seq ZYX)
cli_case(stream_no_final_newline --stdout-is [[0,0,0\n0,0,0]] --stdin-printf [[1,0,0,0\n1,0,0,0]] -- ${Q} quat2euler --seq ZYX)
cli_case(stream_header --stdout-is "0,0,0" --stdin-printf [[w,x,y,z\n1,0,0,0\n]] -- ${Q} quat2euler --seq ZYX --header)
cli_case(stream_comments_blanks --stdout-is [[0,0,0\n0,0,0]] --stdin-printf [[# quaternions\n\n   \n1 0 0 0\n\t# note\n 1 ,\t0, 0 ,0 \n]] -- ${Q} quat2euler --seq ZYX)
cli_case(stream_empty_input --stdout-empty --stderr-empty -- ${Q} quat2euler --seq ZYX)
cli_case(stream_text --stdout-lines 64 --stdout "° +regular$" --stdin "${D}/quats.csv" -- ${Q} quat2euler --seq ZYX --format text)
cli_case(stream_json --stdout-lines 64 --stdout-not "^[^{]" --stdout [=["status":"regular","distance":]=] --stdin "${D}/quats.csv" -- ${Q} quat2euler --seq ZYX --format json)
cli_case(stream_status_column --stdout-lines 64 --stdout-not "regular$|near_singular$" --stdout-not ",regular$" --stdin "${D}/quats.csv" -- ${Q} quat2euler --seq ZYX)
cli_case(stream_status_column_on --stdout-lines 64 --stdout-not "[0-9]$" --stdin "${D}/quats.csv" -- ${Q} quat2euler --seq ZYX --status)
cli_case(stream_matrix_text --stdout-lines 64 --stdout [=[^\[ .*; .*; .* \]$]=] --stdin "${D}/quats.csv" -- ${Q} quat2matrix --format text)
cli_case(stream_output_file --stdout-is [[0,0,0\n0,0,0]] --stdin-printf [[1,0,0,0\n1,0,0,0\n]]
         -- sh -c [[f=$(mktemp) && "$0" quat2euler --seq ZYX --output "$f" && cat "$f" && rm -f "$f"]] ${Q})
# 300000 records: many 4096-record blocks and 1 MiB read blocks (records span their edges).
cli_case(stream_large --stdout-lines 300000 --stdout-not "[^0-9,.e-]" --stderr-empty
         --stdin-cmd [[seq 300000 | awk '{ printf "%.17g,%.17g,0.25,0.5\n", 1 + $1 % 7, $1 / 3e5 }']]
         -- ${Q} quat2euler --seq ZYX)
cli_case(stream_order_kept --stdout-is [[-1,0,0,0,-1,0,0,0,1\n1,0,0,0,1,0,0,0,1\n1,0,0,0,-1,0,0,0,-1]]
         --stdin-printf [[0 0 0 1\n1,0,0,0\n0 1 0 0\n]] -- ${Q} quat2matrix)
cli_case(on_error_skip --stdout-is [[0,0,0\n0,0,0]] --stderr "line 2, field 2: \"x\" is not a number" --stderr "1 bad record skipped"
         --stdin-printf [[1,0,0,0\n1,x,0,0\n1,0,0,0\n]] -- ${Q} quat2euler --seq ZYX --on-error skip)
cli_case(on_error_nan --stdout-is [[0,0,0\nnan,nan,nan\nnan,nan,nan\n0,0,0]] --stderr "2 bad records written as NaN rows"
         --stdin-printf [[1,0,0,0\n1,x,0,0\n0,0,0,0\n1,0,0,0\n]] -- ${Q} quat2euler --seq ZYX --on-error nan)
cli_case(on_error_nan_status --stdout-is [[0,0,0,singular\nnan,nan,nan,error]]
         --stdin-printf [[1,0,0,0\n1,2,3\n]] -- ${Q} quat2euler --seq zyz --on-error nan --status)
# A NaN row has the columns (keys) of a good row; JSON has no NaN, so the numbers are null.
cli_case(on_error_nan_json --stdout [=[^\{"sequence":"ZYX","angles":\[null,null,null\],"unit":"deg","status":"error","distance":null\}$]=] --stdout-lines 2
         --stderr "line 2, field 2: \"x\" is not a number"
         --stdin-printf [[1,0,0,0\n1,x,0,0\n]] -- ${Q} quat2euler --seq ZYX --on-error nan --format json)
cli_case(stop_keeps_previous_rows --rc 2 --stdout-is "0,0,0" --stderr [=[^quatregion: line 2, field 3: "1\.2\.3" is not a number$]=]
         --stdin-printf [[1,0,0,0\n0,0,1.2.3,0\n1,0,0,0\n]] -- ${Q} quat2euler --seq ZYX)
cli_case(closed_pipe --stderr "rc=1" --stderr "write error on standard output: Broken pipe"
         -- sh -c [[yes 1,0,0,0 | head -n 3000000 | {
  "$0" quat2euler --seq ZYX
  echo "rc=$?" >&2
} | head -n 1 > /dev/null]] ${Q})

# --- bad inputs: exit status 2 (1 for I/O), a useful message, nothing on stdout --------------------
cli_bad(seq_mixed_case "--seq \"ZyX\": mixed case" --stdout-empty -- ${Q} quat2euler --seq ZyX 1 0 0 0)
cli_bad(seq_repeated "--seq \"ZZX\": two neighbouring axes are equal" --stdout-empty -- ${Q} quat2euler --seq ZZX 1 0 0 0)
cli_bad(seq_length "--seq \"ZY\": a sequence is exactly three axis letters" --stdout-empty -- ${Q} quat2euler --seq ZY 1 0 0 0)
cli_bad(seq_letter "--seq \"ABC\": axis letters must be x, y or z" --stdout-empty -- ${Q} euler2quat --seq ABC 1 0 0)
cli_bad(seq_empty "--seq \"\": empty sequence" --stdout-empty -- sh -c [["$0" euler2quat --seq "" 1 0 0]] ${Q})
cli_bad(seq_missing "--seq is required" --stdout-empty -- ${Q} quat2euler 1 0 0 0)
cli_bad(seq_no_argument "--seq" --stdout-empty -- ${Q} quat2euler --seq)
cli_bad(from_bad "--from \"XYY\"" --stdout-empty -- ${Q} euler2euler --from XYY --to ZYX 1 2 3)
cli_bad(to_bad "--to \"zYx\": mixed case" --stdout-empty -- ${Q} euler2euler --from ZYX --to zYx 1 2 3)
cli_bad(unknown_option "--frobnicate" --stdout-empty -- ${Q} quat2euler --seq ZYX --frobnicate 1 0 0 0)
cli_bad(unknown_command "unknown command \"quat2eular\"" --stdout-empty -- ${Q} quat2eular --seq ZYX 1 0 0 0)
cli_bad(no_command "subcommand" --stdout-empty -- ${Q})
cli_bad(bad_format "--format \"xml\": use text, csv or json" --stdout-empty -- ${Q} quat2euler --seq ZYX --format xml 1 0 0 0)
cli_bad(bad_policy "--on-error \"ignore\": use stop, skip or nan" --stdout-empty -- ${Q} quat2euler --seq ZYX --on-error ignore)
cli_bad(number_dots "command line, field 4: \"1\\.2\\.3\" is not a number" --stdout-empty -- ${Q} quat2euler --seq ZYX 1 0 0 1.2.3)
cli_bad(number_word "field 1: \"abc\" is not a number" --stdout-empty -- ${Q} quat2euler --seq ZYX abc 0 0 0)
cli_bad(number_exponent "field 2: \"1e\" is not a number" --stdout-empty -- ${Q} euler2quat --seq ZYX 1 1e 0)
cli_bad(number_hex "field 1: \"0x10\" is not a number" --stdout-empty -- ${Q} euler2quat --seq ZYX 0x10 0 0)
cli_bad(number_signs "field 1: \"\\+-1\" is not a number" --stdout-empty -- ${Q} euler2quat --seq ZYX +-1 0 0)
cli_bad(number_nan "field 2: \"nan\" is not a finite number" --stdout-empty -- ${Q} quat2euler --seq ZYX 1 nan 0 0)
cli_bad(number_inf "field 3: \"inf\" is not a finite number" --stdout-empty -- ${Q} euler2quat --seq ZYX 1 0 inf)
cli_bad(stream_minus_inf "line 1, field 2: \"-infinity\" is not a finite number" --stdout-empty
        --stdin-printf [[1,-infinity,0,0\n]] -- ${Q} quat2euler --seq ZYX)
# "-inf" on the command line would read as the short options "-i nf": refused as a number.
cli_bad(number_minus_inf "field 2: \"-inf\" is not a finite number" --stdout-empty -- ${Q} quat2euler --seq ZYX 0 -inf 0 0)
cli_bad(number_minus_nan "field 1: \"-nan\" is not a finite number" --stdout-empty -- ${Q} euler2quat --seq ZYX -nan 0 0)
cli_bad(option_minus_inf "--initial-quat \"-inf\": not a finite number" --stdout-empty
        -- ${Q} simulate --maneuver "${CMAKE_SOURCE_DIR}/examples/paper_demo.maneuver" --initial-quat 1 -inf 0 0)
cli_bad(number_overflow "field 1: \"1e400\" is out of the range of a double" --stdout-empty -- ${Q} euler2quat --seq ZYX 1e400 0 0)
cli_bad(zero_quaternion "command line: the zero quaternion is not a rotation" --stdout-empty -- ${Q} quat2euler --seq ZYX 0 0 0 0)
cli_bad(stream_zero_quaternion "^quatregion: line 2: the zero quaternion is not a rotation$" --stdout-is "0,0,0"
        --stdin-printf [[1,0,0,0\n0,0,0,0\n]] -- ${Q} quat2euler --seq ZYX)
cli_bad(quat2matrix_zero "the zero quaternion is not a rotation" --stdout-empty -- ${Q} quat2matrix 0 0 0 0)
cli_bad(too_few_values "expected 4 numbers \\(w x y z\\), found 3" --stdout-empty -- ${Q} quat2euler --seq ZYX 1 0 0)
cli_bad(too_many_values "expected 4 numbers \\(w x y z\\), found 5" --stdout-empty -- ${Q} quat2euler --seq ZYX 1 0 0 0 0)
cli_bad(too_few_scalar_last "expected 4 numbers \\(x y z w\\), found 2" --stdout-empty -- ${Q} quat2euler --seq ZYX --scalar-last 1 0)
cli_bad(stream_too_few "line 2, expected 3 numbers \\(three angles\\), found 2" --stdout-is "1,0,0,0"
        --stdin-printf [[0,0,0\n1,2\n]] -- ${Q} euler2quat --seq ZYX)
cli_bad(stream_too_many "line 1, expected 9 numbers \\(the matrix row by row\\), found 10" --stdout-empty
        --stdin-printf [[1 0 0 0 1 0 0 0 1 7\n]] -- ${Q} matrix2quat)
cli_bad(empty_field "line 1, field 2: empty field" --stdout-empty --stdin-printf [[1,,0,0\n]] -- ${Q} quat2euler --seq ZYX)
cli_bad(trailing_comma "line 1, field 5: empty field" --stdout-empty --stdin-printf [[1,0,0,0,\n]] -- ${Q} quat2euler --seq ZYX)
cli_bad(leading_comma "line 1, field 1: empty field" --stdout-empty --stdin-printf [[,1,0,0,0\n]] -- ${Q} quat2euler --seq ZYX)
cli_bad(line_numbers_count_comments "line 3, expected 4 numbers" --stdout-is "0,0,0"
        --stdin-printf [[# c\n1,0,0,0\n1,0,0\n]] -- ${Q} quat2euler --seq ZYX)
cli_bad(huge_line "line 2: longer than 1 MiB" --stdout-is "0,0,0"
        --stdin-cmd [[echo 1,0,0,0 && head -c 1100000 /dev/zero | tr '\000' 1 && echo]]
        -- ${Q} quat2euler --seq ZYX)
cli_bad(nul_bytes "line 1: binary data" --stdout-empty --stdin-printf [[1,0\000,0,0\n]] -- ${Q} quat2euler --seq ZYX)
cli_bad(binary_garbage "line 1: binary data" --stdout-empty --stdin-cmd [[head -c 3000 /dev/urandom | tr '\n\000-\037' 'x\001' && echo]]
        -- ${Q} quat2euler --seq ZYX)
cli_bad(high_bytes [=[field 1: "\\xff\\xfe" is not a number]=] --stdout-empty --stdin-printf [[\377\376 0 0 0\n]] -- ${Q} quat2euler --seq ZYX)
cli_bad(missing_input "cannot open input file \"/nonexistent/q.csv\": No such file" --stdout-empty
        -- ${Q} quat2euler --seq ZYX --input /nonexistent/q.csv)
cli_bad(unwritable_output "cannot open output file \"/nonexistent/dir/out.csv\"" --stdout-empty
        -- ${Q} quat2euler --seq ZYX --output /nonexistent/dir/out.csv 1 0 0 0)
cli_bad(values_and_input "on the command line or --input, not both" --stdout-empty
        -- ${Q} quat2euler --seq ZYX --input "${D}/quats.csv" 1 0 0 0)
cli_bad(matrix_reflection "not a rotation matrix: a reflection, determinant = -1" --stdout-empty
        -- ${Q} matrix2quat 1 0 0 0 1 0 0 0 -1)
cli_bad(matrix_reflection_normalize "a reflection" --stdout-empty -- ${Q} matrix2quat --normalize 1 0 0 0 1 0 0 0 -1)
cli_bad(matrix_singular "not a rotation matrix: singular" --stdout-empty -- ${Q} matrix2quat 1 0 0 0 1 0 0 0 0)
cli_bad(matrix_zero "not a rotation matrix: all entries are zero" --stdout-empty -- ${Q} matrix2quat --normalize 0 0 0 0 0 0 0 0 0)
cli_bad(matrix_not_orthogonal "not a rotation matrix: \\|\\|R\\^T R - I\\|\\| = .* --normalize" --stdout-empty
        -- ${Q} matrix2quat 0 -1.001 0 1 0 0 0 0 1)
cli_bad(matrix_huge_not_normalized "not a rotation matrix" --stdout-empty -- ${Q} matrix2quat 1e308 0 0 0 1e308 0 0 0 1e308)
cli_bad(matrix_nearly_singular_normalize "not a rotation matrix: singular|cannot be normalised" --stdout-empty
        -- ${Q} matrix2quat --normalize 1 0 0 0 1 0 0 0 1e-300)
cli_bad(matrix_bad_tol "--tol \"-1\": must be >= 0" --stdout-empty -- ${Q} matrix2quat --tol -1 1 0 0 0 1 0 0 0 1)
cli_bad(euler_nan "field 1: \"NaN\" is not a finite number" --stdout-empty -- ${Q} euler2euler --from ZYX --to XYZ NaN 0 0)

# I/O failures: exit status 1.
cli_case(bad.dev_full_values --rc 1 --stderr "write error on \"/dev/full\": No space left" --stdout-empty
         -- ${Q} quat2euler --seq ZYX --output /dev/full 1 0 0 0)
cli_case(bad.dev_full_stream --rc 1 --stderr "write error on standard output: No space left"
         --stdin "${D}/quats.csv" -- sh -c [["$0" quat2euler --seq ZYX > /dev/full]] ${Q})
set_tests_properties(cli.bad.dev_full_values cli.bad.dev_full_stream PROPERTIES LABELS "cli;cli-bad")
# An input that cannot be read as a file is a usage error (exit 2) with the reason.
cli_bad(input_directory "cannot read input file \"/\": Is a directory" --stdout-empty
        -- ${Q} quat2euler --seq ZYX --input /)

# === region, paper, table1, simulate, identify ==================================================
foreach(cmd region paper table1 simulate identify)
  cli_case(help_${cmd} --stdout "Example" --stdout "quatregion ${cmd}" --stderr-empty -- ${Q} ${cmd} --help)
endforeach()

# --- region -----------------------------------------------------------------------------------
cli_case(region_text --stdout "^region  Oct\\(1\\)  octant  signs \\(\\+, -, -\\)$" --stderr-empty
         -- ${Q} region 0.339 -0.0683 -1.97)
cli_case(region_quad13_csv --stdout-is "13,Quad(13),quadrant,0,-1,1" -- ${Q} region --format csv 0 -1 2)
cli_case(region_axis_json --stdout-is [=[{"region":26,"name":"Axe(26)","kind":"axis","signs":[0,0,-1]}]=]
         -- ${Q} region --format json 0 0 -5)
cli_case(region_stream --stdout-is [[18,Quad(18),quadrant,1,1,0\n21,Axe(21),axis,0,0,1\n5,Oct(5),octant,-1,-1,1]]
         --stdin-printf [[1 1 0\n0,0,3\n-1 -1 1\n]] -- ${Q} region)
# Exact tests by default: a 1e-16 residue leaves the axis (as in Table 1); --tol absorbs it.
cli_case(region_residue_exact --stdout-is "18,Quad(18),quadrant,1,1,0" -- ${Q} region --format csv 1 1e-16 0)
cli_case(region_residue_tol --stdout-is "23,Axe(23),axis,1,0,0" -- ${Q} region --format csv --tol 1e-12 1 1e-16 0)
cli_bad(region_zero "command line: the zero vector has no region" --stdout-empty -- ${Q} region 0 0 0)
cli_bad(region_within_tol "within --tol of 0" --stdout-empty -- ${Q} region --tol 0.1 0.01 0 0)
cli_bad(region_nan "field 2: \"nan\" is not a finite number" --stdout-empty -- ${Q} region 1 nan 0)
cli_bad(region_stream_zero "^quatregion: line 2: the zero vector has no region$" --stdout-is "23,Axe(23),axis,1,0,0"
        --stdin-printf [[1 0 0\n0 0 0\n]] -- ${Q} region)
cli_bad(region_stream_field "line 1, field 3: \"z\" is not a number" --stdout-empty --stdin-printf [[1 0 z\n]] -- ${Q} region)
cli_bad(region_bad_tol "--tol \"-1\": must be >= 0" --stdout-empty -- ${Q} region --tol -1 1 0 0)

# --- paper ------------------------------------------------------------------------------------
# The README's first command.
cli_case(paper_readme --stdout "^t' = Q\\* t Q +0\\.338982228502 +-0\\.0683254158394 +-1\\.96987885067$"
         --stdout "^region \\(Eq\\. 35\\) +Oct\\(1\\)  octant  signs \\(\\+, -, -\\)$"
         --stdout "^Display1 \\(Arrangement 2 of t'\\) +-1\\.98651262339° +80\\.2360121457° +-11\\.3958759442°$"
         --stdout "^exact: XYZ Euler of the rotation .*regular$" --stdout "roll passed through, not computed"
         --stdout "^error of the paper's method +pointing error 0\\.192472611642°" --stderr-empty
         -- ${Q} paper --seq ZYX -- -78.3 -33.3 85.5)
cli_case(paper_csv --stdout [=[^ZYX,-78\.3,-33\.3,85\.5,0\.668381756[0-9]*,.*,1,Oct\(1\),0,80\.236012[0-9]*,-11\.39587594[0-9]*,-1\.98651262[0-9]*,.*,regular,0\.19247261[0-9]*$]=]
         -- ${Q} paper --seq ZYX --format csv -- -78.3 -33.3 85.5)
cli_case(paper_json --stdout [=[^\{"preset":"faithful","unit":"deg","sequence":"ZYX",.*"region":1,"region_name":"Oct\(1\)".*"exact_xyz":\{"roll":-67\.71.*"status":"regular"\}]=]
         -- ${Q} paper --seq ZYX --format json -- -78.3 -33.3 85.5)
cli_case(paper_vector --stdout "^region \\(Eq\\. 35\\) +Quad\\(13\\)  quadrant" --stdout-not "XYZ Euler of the rotation"
         -- ${Q} paper --vector 0 -1 2)
cli_case(paper_corrected --stdout "^preset corrected|preset corrected: t' = Q t Q\\*" --stdout "pi exact"
         -- ${Q} paper --seq ZYX --preset corrected -- -78.3 -33.3 85.5)
# Under faithful() the exact XYZ angles describe Q*, the inverse rotation: the output says so
# (and under corrected() it does not).
cli_case(paper_exact_is_inverse --stdout "^  \\(of Q\\*, the inverse of the input's rotation Q" --stderr-empty
         -- ${Q} paper --seq ZYX -- -78.3 -33.3 85.5)
cli_case(paper_corrected_exact_is_q --stdout-not "inverse of the input's rotation"
         -- ${Q} paper --seq ZYX --preset corrected -- -78.3 -33.3 85.5)
# The active sandwich of Eq. 19 gives another t' (the inverse rotation): region Oct(6), not Oct(1).
cli_case(paper_sandwich_active --stdout "^region \\(Eq\\. 35\\) +Oct\\(6\\)" --stdout "with overrides"
         -- ${Q} paper --seq ZYX --sandwich active -- -78.3 -33.3 85.5)
cli_case(paper_stream --stdout-lines 2 --stdout "^ZYX,10,20,30,.*,regular," --stdin-printf [[10,20,30\n0,0,0\n]]
         -- ${Q} paper --seq ZYX)
cli_bad(paper_no_seq "--seq is required" --stdout-empty -- ${Q} paper 1 2 3)
cli_bad(paper_seq_and_vector "not both" --stdout-empty -- ${Q} paper --seq ZYX --vector 1 2 3)
cli_bad(paper_zero_vector "command line: t' is the zero vector: no region" --stdout-empty -- ${Q} paper --vector 0 0 0)
cli_bad(paper_bad_preset "--preset \"exact\": use faithful or corrected" --stdout-empty -- ${Q} paper --seq ZYX --preset exact 1 2 3)
cli_bad(paper_bad_sandwich "--sandwich \"both\": use active or passive" --stdout-empty -- ${Q} paper --seq ZYX --sandwich both 1 2 3)
cli_bad(paper_bad_angle "field 2: \"x\" is not a number" --stdout-empty -- ${Q} paper --seq ZYX 1 x 3)

# Every row of Table 1 (data: tests/data/perumal2011_table1.csv, corrected labels) must give
# the printed region through `quatregion paper --seq SEQ A1 A2 A3`.
file(STRINGS "${PROJECT_SOURCE_DIR}/tests/data/perumal2011_table1.csv" _t1_lines)
set(_t1_count 0)
foreach(_line IN LISTS _t1_lines)
  if(_line MATCHES "^([0-9]+),[A-Z]+,[^,]*,[^,]*,[^,]*,([A-Z]+),([^,]*),([^,]*),([^,]*),[^,]*,[^,]*,[^,]*,[^,]*,[^,]*,[^,]*,([0-9]+),")
    set(_row ${CMAKE_MATCH_1})
    set(_seq ${CMAKE_MATCH_2})
    set(_a1 ${CMAKE_MATCH_3})
    set(_a2 ${CMAKE_MATCH_4})
    set(_a3 ${CMAKE_MATCH_5})
    set(_n ${CMAKE_MATCH_6})
    if(_n LESS_EQUAL 8)
      set(_name "Oct\\(${_n}\\)")
    elseif(_n LESS_EQUAL 20)
      set(_name "Quad\\(${_n}\\)")
    else()
      set(_name "Axe\\(${_n}\\)")
    endif()
    cli_case(paper_table1_row_${_row} --stdout "^region \\(Eq\\. 35\\) +${_name}  " --stderr-empty
             -- ${Q} paper --seq ${_seq} -- ${_a1} ${_a2} ${_a3})
    math(EXPR _t1_count "${_t1_count} + 1")
  endif()
endforeach()
if(NOT _t1_count EQUAL 26)
  message(FATAL_ERROR "src/cli/tests: expected 26 rows in perumal2011_table1.csv, parsed ${_t1_count}")
endif()

# --- table1 -----------------------------------------------------------------------------------
cli_case(table1_text --stdout "^row 26  XZX" --stdout "corrected: printed sequence YZY, used ZYZ"
         --stdout "^reproduced with preset faithful: regions 26/26, Display1 25/26 rows \\(77/78 values\\), Display2 25/26 rows \\(76/78 values\\)"
         --stderr-empty -- ${Q} table1)
cli_case(table1_csv --stdout-lines 27 --stdout "^1,ZYX,ZYX,-78\\.3,-33\\.3,85\\.5,1,1,true," --stdout "^# counts"
         -- ${Q} table1 --format csv)
cli_case(table1_json --stdout-lines 27 --stdout [=[^\{"counts":\{"preset":"faithful","corrections":true,"regions":26,"display1_rows":25,"display1_values":77,"display2_rows":25,"display2_values":76]=]
         -- ${Q} table1 --format json)
# As printed (no corrections) rows 3, 4, 19, 20 cannot reproduce: fewer regions match.
cli_case(table1_as_printed --stdout "^reproduced with preset faithful \\(as printed, no corrections\\): regions 2[0-5]/26"
         -- ${Q} table1 --as-printed)
cli_bad(table1_bad_format "--format \"xml\"" --stdout-empty -- ${Q} table1 --format xml)

# --- simulate ---------------------------------------------------------------------------------
set(FLIGHT_HEADER "t,x,y,z,qw,qx,qy,qz,roll,pitch,yaw,region,paper_roll,paper_pitch,paper_yaw,cart_alpha,cart_beta,cart_gamma,status")
cli_case(simulate_header --stdout-is "${FLIGHT_HEADER}"
         -- sh -c [["$0" simulate --maneuver "$1" | head -n 1]] ${Q} "${D}/turn.maneuver")
# floor(duration / dt) + 1 rows plus the header; default duration = last end + 1 s.
cli_case(simulate_rows_duration --stdout-lines 252 -- ${Q} simulate --maneuver "${D}/turn.maneuver" --duration 2.5 --dt 0.01)
cli_case(simulate_rows_default --stdout-lines 1902 -- ${Q} simulate --maneuver "${PROJECT_SOURCE_DIR}/examples/paper_demo.maneuver")
cli_case(simulate_rows_decimal --stdout-lines 39 -- ${Q} simulate --maneuver "${D}/still.maneuver" --duration 3.7 --dt 0.1)
# The t = 0 row is the initial attitude (scipy reference, make_cli2_reference.py).
cli_case(simulate_initial --compare "${D}/simulate_initial.csv" 1e-12
         -- sh -c [["$0" simulate --maneuver "$1" --initial-euler ZYX 30 20 10 --launch 1 2 3 --duration 0 | sed -n 2p | cut -d, -f1-11]]
         ${Q} "${D}/still.maneuver")
cli_case(simulate_initial_quat --stdout "^0,0,0,0,0\\.7071067811865475[0-9]*,0,0,0\\.707106781186547[0-9]*,0,0,90,22,"
         -- ${Q} simulate --maneuver "${D}/still.maneuver" --initial-quat 1 0 0 1 --duration 0)
# A constant-rate turn against its closed form (rows t = 0.5, 1, 2, 3).
cli_case(simulate_turn_closed_form --compare "${D}/simulate_turn.csv" 1e-9
         -- sh -c [["$0" simulate --maneuver "$1" --dt 0.01 --duration 3 | sed -n -e 52p -e 102p -e 202p -e 302p | cut -d, -f1-11]]
         ${Q} "${D}/turn.maneuver")
# Region columns along the turn: +X axis at t = 0, Quad(18) while turning, +Y axis after.
cli_case(simulate_turn_regions --stdout-is [[23\n18\n22]]
         -- sh -c [["$0" simulate --maneuver "$1" --dt 1 --duration 3 | sed -n 2,4p | cut -d, -f12]]
         ${Q} "${D}/turn.maneuver")
# paper_roll is the running sum of the body-x commands (10 deg over [0, 1], then held).
cli_case(simulate_paper_roll --stdout-is [[0\n5\n10\n10]]
         -- sh -c [[f=$(mktemp) && printf '0,1,body,x,10\n' > "$f" && "$0" simulate --maneuver "$f" --dt 0.5 --duration 1.5 | sed 1d | cut -d, -f13 && rm -f "$f"]]
         ${Q})
cli_case(simulate_json --stdout-lines 4 --stdout-not "^[^{]"
         --stdout [=[^\{"t":0,"x":0,"y":0,"z":0,"qw":1,"qx":0,"qy":0,"qz":0,"roll":0,"pitch":0,"yaw":0,"region":23,.*"status":"regular"\}$]=]
         -- ${Q} simulate --maneuver "${D}/turn.maneuver" --format json --dt 1 --duration 3)
cli_case(simulate_out_file --stdout-is "${FLIGHT_HEADER}" --stderr-empty
         -- sh -c [[f=$(mktemp) && "$0" simulate --maneuver "$1" --out "$f" && head -n 1 "$f" && rm -f "$f"]] ${Q} "${D}/turn.maneuver")
foreach(bad frame "2: unknown frame 'sideways'" axis "2: unknown axis 'w'" order "2: t_end \\(2\\) is before t_start \\(3\\)"
            number "2: t_end is not a finite number: 'two'" nan "2: angle_deg is not a finite number: 'nan'"
            fields "2: expected 5 fields")
  if(NOT DEFINED _bad_name)
    set(_bad_name ${bad})
  else()
    cli_bad(simulate_bad_${_bad_name} "^quatregion: .*bad_${_bad_name}\\.maneuver:${bad}" --stdout-empty
            -- ${Q} simulate --maneuver "${D}/bad_${_bad_name}.maneuver")
    unset(_bad_name)
  endif()
endforeach()
cli_bad(simulate_missing_file "cannot open maneuver file" --stdout-empty -- ${Q} simulate --maneuver /nonexistent/x.maneuver)
cli_bad(simulate_unwritable_out "cannot open output file \"/nonexistent/dir/flight.csv\"" --stdout-empty
        -- ${Q} simulate --maneuver "${D}/turn.maneuver" --out /nonexistent/dir/flight.csv)
cli_bad(simulate_no_maneuver "--maneuver is required" --stdout-empty -- ${Q} simulate)
cli_bad(simulate_both_initial "--initial-euler or --initial-quat, not both" --stdout-empty
        -- ${Q} simulate --maneuver "${D}/turn.maneuver" --initial-euler ZYX 1 2 3 --initial-quat 1 0 0 0)
cli_bad(simulate_bad_dt "--dt \"0\": must be > 0" --stdout-empty -- ${Q} simulate --maneuver "${D}/turn.maneuver" --dt 0)
cli_bad(simulate_bad_integrator "--integrator \"euler\"" --stdout-empty -- ${Q} simulate --maneuver "${D}/turn.maneuver" --integrator euler)
cli_bad(simulate_bad_format "--format \"text\": use csv or json" --stdout-empty -- ${Q} simulate --maneuver "${D}/turn.maneuver" --format text)

# --- identify (numbers from scipy: make_cli2_reference.py; reference = our ZYX 30 20 10) -------
set(IDQ --quat 0.9515485246437885 0.03813457647485015 0.189307857412 0.2392983377447303)
cli_case(identify_scipy_extrinsic --stdout "^ +1\\. extrinsic xyz \\(axes code 'sxyz'\\), active, radians: residual"
         --stderr-empty -- ${Q} identify ${IDQ} --printed 0.17453292519943292 0.34906585039886573 0.5235987755982989)
cli_case(identify_w_last --stdout "^ +1\\. Hamilton \\(ij = k\\), w-last \\(x, y, z, w\\), active"
         -- ${Q} identify --euler ZYX 30 20 10 --printed 0.03813457647485015 0.189307857412 0.2392983377447303 0.9515485246437885)
cli_case(identify_jpl --stdout "JPL \\(ij = -k\\), w-last \\(x, y, z, w\\), active \\(C\\(q\\) = R\\)"
         --stdout "Hamilton-passive and JPL-active"
         -- ${Q} identify ${IDQ} --printed -0.03813457647485015 -0.189307857412 -0.2392983377447303 0.9515485246437885)
cli_case(identify_passive_matrix --stdout "^ +1\\. row-major, passive \\(DCM: M = R\\^T\\)" --stdout "column-major, active"
         -- ${Q} identify --euler ZYX 30 20 10 --printed 0.8137976813493736 0.4698463103929541 -0.34202014332566866
            -0.44096961052988237 0.8825641192593855 0.16317591116653482 0.37852230636979245 0.01802831123629728 0.9254165783983233)
cli_case(identify_ambiguous --stdout "^[0-9]+ conventions match" --stdout "genuinely different conventions fit"
         -- ${Q} identify --euler ZYX 30 0 0 --printed 0 0 0.5235987755982988)
cli_case(identify_four_decimals --stdout "w-last" -- ${Q} identify --euler ZYX 30 20 10 --tol 1e-3 --printed 0.0381 0.1893 0.2393 0.9515)
cli_case(identify_json --stdout [=[^\{"status":"matched","kind":"euler_angles",.*"matches":\[\{"description":"extrinsic xyz.*\]\}$]=]
         -- ${Q} identify ${IDQ} --format json --printed 0.17453292519943292 0.34906585039886573 0.5235987755982989)
cli_case(identify_no_match --rc 1 --stdout "^no convention matches. the closest:" --stderr "no convention matches within"
         -- ${Q} identify ${IDQ} --printed 0.1 0.2 0.3)
cli_bad(identify_bad_count "--printed: expected 4 numbers .* found 2" --stdout-empty -- ${Q} identify ${IDQ} --printed 1 2)
cli_bad(identify_no_reference "give the reference rotation" --stdout-empty -- ${Q} identify --printed 1 2 3)
cli_bad(identify_two_references "not several" --stdout-empty -- ${Q} identify ${IDQ} --euler ZYX 1 2 3 --printed 1 2 3)
cli_bad(identify_bad_matrix "--matrix: not a rotation matrix" --stdout-empty -- ${Q} identify --matrix 1 0 0 0 1 0 0 0 -1 --printed 1 2 3)
cli_bad(identify_nan "--printed \"nan\": not a finite number" --stdout-empty -- ${Q} identify ${IDQ} --printed 1 nan 3)
# identify returns codes; the CLI writes the reasons. A non-rotation is never a match.
cli_bad(identify_zero_printed "--printed: zero_quaternion; the four numbers are all zero" --stdout-empty
        -- ${Q} identify ${IDQ} --printed 0 0 0 0)
cli_bad(identify_tiny_matrix "--printed: not_a_rotation; the nine numbers are not a rotation: not_orthogonal" --stdout-empty
        -- ${Q} identify --quat 1 0 0 0 --printed 5e-324 0 0 0 5e-324 0 0 0 5e-324)
cli_bad(identify_squashed_matrix "not_a_rotation.*determinant 0.5" --stdout-empty
        -- ${Q} identify --quat 1 0 0 0 --printed 1 0 0 0 1 0 0 0 0.5)
# three.js Euler 'YXZ' of our ZYX (30, 20, 10) prints (x, y, z) by axis (scipy as_euler('YXZ')).
cli_case(identify_three_js_by_axis --stdout "^ +1\\. intrinsic YXZ \\(axes code 'ryxz'\\), active, radians, angles by axis"
         --stdout "printed this way by: three.js, Blender mathutils"
         -- ${Q} identify ${IDQ} --tools --printed -0.018029287972798125 0.3882657655270323 0.4892031860769289)
cli_case(identify_tools --stdout "printed this way by: scipy, transforms3d, ROS tf2, glm, Ceres, three.js, Blender mathutils, PX4/ArduPilot"
         --stdout "known tools print" -- ${Q} identify ${IDQ} --tools --printed 0.17453292519943292 0.34906585039886573 0.5235987755982989)
# Any finite non-zero scale of the reference (issue: scale overflow and underflow).
cli_case(identify_huge_reference --stdout "^reference   quaternion .w, x, y, z. = .0.707106781187, 0, 0, 0.707106781187."
         --stdout "^2 conventions match" -- ${Q} identify --quat 1.7e308 0 0 1.7e308 --printed 0.7071067811865476 0 0 0.7071067811865476)
cli_case(identify_tiny_reference --stdout "^reference   quaternion .w, x, y, z. = .0.707106781187, 0, 0, 0.707106781187."
         --stdout "components [0-9.e-]+$" -- ${Q} identify --quat 1e-320 0 0 1e-320 --printed 0 0 0.7071067811865476 0.7071067811865476)
cli_case(identify_no_tools_by_default --stdout-not "printed this way by" --stdout-not "known tools"
         -- ${Q} identify ${IDQ} --printed 0.17453292519943292 0.34906585039886573 0.5235987755982989)
cli_case(identify_unity_left_handed --stdout "Unity" --stdout "left-handed tool"
         -- ${Q} identify ${IDQ} --tools --printed -1.0330021084673082 22.24598969411496 28.029277886561104)
cli_case(identify_json_codes --stdout [=["note_codes":."several_tools".,]=] --stdout [=["tools":."scipy",]=]
         -- ${Q} identify ${IDQ} --format json --printed 0.17453292519943292 0.34906585039886573 0.5235987755982989)
cli_case(paper_vector_stream --stdout-lines 2 --stdout "^vector,0,-1,2,,,,,0,-1,2,13,Quad\\(13\\),"
         --stdout "^vector,0,0,-3,,,,,0,0,-3,26,Axe\\(26\\)," --stdin-printf [[0 -1 2\n0,0,-3\n]] -- ${Q} paper --vector)

# === defect classes (issue 11): each pinned at the shared mechanism ==============================
# --- exit statuses (docs/cli.md): 0 success, 1 I/O error, 2 usage error / bad record ----------------
cli_case(exit_0_success --rc 0 --stdout-is "1,0,0,0" -- ${Q} euler2quat --seq ZYX --format csv 0 0 0)
cli_case(exit_2_usage --rc 2 --stdout-empty --stderr "--seq is required" -- ${Q} euler2quat 0 0 0)
cli_case(exit_2_bad_record --rc 2 --stdout-empty --stderr "line 1, field 1" --stdin-printf [[x,0,0\n]] -- ${Q} euler2quat --seq ZYX)
cli_case(exit_1_write_error --rc 1 --stderr "write error" -- sh -c [["$0" euler2quat --seq ZYX 0 0 0 > /dev/full]] ${Q})
cli_case(help_dev_full --stderr "rc=1" --stderr "quatregion: write error on standard output: No space left"
         -- sh -c [["$0" --help > /dev/full
 echo "rc=$?" >&2]] ${Q})
cli_case(help_command_dev_full --stderr "rc=1" --stderr "write error on standard output"
         -- sh -c [["$0" paper --help > /dev/full
 echo "rc=$?" >&2]] ${Q})

# --- 2: one number rule: out of range is an error, underflow reads as 0, everywhere --------------------
string(REPEAT "0" 400 _zeros400)
cli_bad(number_overflow_long "field 1: \"1000000000000000000000000000000000000000\\.\\.\\.\" is out of the range of a double"
        --stdout-empty -- ${Q} euler2quat --seq ZYX "1${_zeros400}e-1" 0 0)
cli_bad(stream_number_overflow_long "line 1, field 2: .* is out of the range of a double" --stdout-empty
        --stdin-printf "0 1${_zeros400} 0\n" -- ${Q} euler2quat --seq ZYX)
cli_case(number_underflow_long --stdout-is "1,0,0,0" -- ${Q} euler2quat --seq ZYX --format csv "0.${_zeros400}1" 0 0)
cli_case(number_underflow_exponent --stdout-is "1,0,0,0" -- ${Q} euler2quat --seq ZYX --format csv 1e-400 -1e-400 0)
cli_case(number_subnormal --stdout-is "0,0,180" -- ${Q} quat2euler --seq ZYX --format csv 0 1e-310 0 0)
cli_bad(option_overflow "--speed \"1e400\": out of the range of a double" --stdout-empty
        -- ${Q} simulate --maneuver "${D}/turn.maneuver" --speed 1e400)
cli_case(maneuver_underflow --stdout-lines 2 --stderr-empty
         -- sh -c [[f=$(mktemp) && printf '0,1,body,x,1e-400\n' > "$f" && "$0" simulate --maneuver "$f" --duration 0
 rc=$?
 rm -f "$f"
 exit $rc]] ${Q})
cli_bad(maneuver_overflow ":1: angle_deg is not a finite number: '1e400' \\(out of the range of a double\\)" --stdout-empty
        -- sh -c [[f=$(mktemp) && printf '0,1,body,x,1e400\n' > "$f" && "$0" simulate --maneuver "$f"
 rc=$?
 rm -f "$f"
 exit $rc]] ${Q})

# --- 3: with exit 0 never NaN or inf; a flight that cannot stay finite is refused or stopped ------------
cli_case(scale_huge_quat2matrix_json --stdout-is [=[{"matrix":[[0,-1,0],[1,0,0],[0,0,1]]}]=]
         -- ${Q} quat2matrix --format json 1.7e308 0 0 1.7e308)
cli_case(scale_tiny_quat2matrix --stdout-is "1,0,0,0,1,0,0,0,1" -- ${Q} quat2matrix --format csv 1e-170 0 0 0)
cli_case(scale_subnormal_quat2euler_stream --stdout-is "0,0,180" --stdin-printf [[0 4.9e-324 0 0\n]] -- ${Q} quat2euler --seq ZYX)
cli_bad(simulate_gain_unstable "--gain 1000 with --dt 0\\.01: gain \\* dt = 10 is beyond the stability limit" --stdout-empty
        -- ${Q} simulate --maneuver "${D}/turn.maneuver" --integrator gain --gain 1000)
cli_bad(simulate_gain_negative "--gain \"-1\": must be >= 0" --stdout-empty
        -- ${Q} simulate --maneuver "${D}/turn.maneuver" --integrator gain --gain -1)
cli_case(simulate_gain_stable --stdout-lines 302 --stdout-not "nan|inf" -- ${Q} simulate --maneuver "${D}/turn.maneuver" --integrator gain --gain 100)
cli_bad(simulate_speed_overflow "--speed 1\\.7e\\+308 over 3 s: the position would leave the range of a double" --stdout-empty
        -- ${Q} simulate --maneuver "${D}/turn.maneuver" --speed 1.7e308)
cli_bad(simulate_rate_overflow ":1: the rate angle_deg / \\(t_end - t_start\\) = 1e308 / \\(0\\.001 - 0\\) is beyond the range of a double"
        --stdout-empty -- sh -c [[f=$(mktemp) && printf '0,0.001,inertial,z,1e308\n' > "$f" && "$0" simulate --maneuver "$f"
 rc=$?
 rm -f "$f"
 exit $rc]] ${Q})
# An increment of 3.6e307 degrees (as written: 0 mod 360) leaves the attitude alone.
cli_case(simulate_huge_instant_angle --stdout "^0,0,0,0,1,0,0,0,0,0,0,23," --stdout-not "nan|inf"
         -- sh -c [[f=$(mktemp) && printf '0,0,inertial,z,3.6e307\n' > "$f" && "$0" simulate --maneuver "$f" --duration 0 | sed -n 2p
rm -f "$f"]] ${Q})
cli_case(simulate_initial_quat_huge --stdout "^0,0,0,0,0\\.707106781186547[0-9]*,0,0,0\\.707106781186547[0-9]*,"
         -- ${Q} simulate --maneuver "${D}/still.maneuver" --initial-quat 1.7e308 0 0 1.7e308 --duration 0)

# --- 4: files survive: validated first, same file refused, written through a temporary file ---------------
cli_case(same_file_refused --stdout "^1,0,0,0$" --stderr "rc=2" --stderr "--output \"q\\.csv\" is the same file as the input \"q\\.csv\""
         -- sh -c [[d=$(mktemp -d) && cd "$d" && printf '1,0,0,0\n' > q.csv && "$0" quat2euler --seq ZYX -i q.csv -o q.csv
 echo "rc=$?" >&2
 cat q.csv
 rm -rf "$d"]] ${Q})
cli_case(same_file_symlink_refused --stdout "^1,0,0,0$" --stderr "rc=2" --stderr "is the same file as the input"
         -- sh -c [[d=$(mktemp -d) && cd "$d" && printf '1,0,0,0\n' > q.csv && ln -s q.csv l.csv && "$0" quat2euler --seq ZYX -i q.csv -o l.csv
 echo "rc=$?" >&2
 cat q.csv
 rm -rf "$d"]] ${Q})
cli_case(same_file_hardlink_refused --stdout "^1,0,0,0$" --stderr "rc=2" --stderr "is the same file as the input"
         -- sh -c [[d=$(mktemp -d) && cd "$d" && printf '1,0,0,0\n' > q.csv && ln q.csv h.csv && "$0" quat2euler --seq ZYX -i h.csv -o q.csv
 echo "rc=$?" >&2
 cat q.csv
 rm -rf "$d"]] ${Q})
cli_case(same_file_stdin_refused --stdout "^1,0,0,0$" --stderr "rc=2" --stderr "is the same file as the input standard input"
         -- sh -c [[d=$(mktemp -d) && cd "$d" && printf '1,0,0,0\n' > q.csv && "$0" quat2euler --seq ZYX -o q.csv < q.csv
 echo "rc=$?" >&2
 cat q.csv
 rm -rf "$d"]] ${Q})
cli_case(simulate_same_file_refused --stdout "^0,1,body,x,10$" --stderr "rc=2" --stderr "--out \"m\" is the same file as the input \"m\""
         -- sh -c [[d=$(mktemp -d) && cd "$d" && printf '0,1,body,x,10\n' > m && "$0" simulate --maneuver m --out m
 echo "rc=$?" >&2
 cat m
 rm -rf "$d"]] ${Q})
cli_case(simulate_bad_config_keeps_file --stdout-is "precious" --stderr "rc=2"
         -- sh -c [[d=$(mktemp -d) && cd "$d" && echo precious > f.csv && "$0" simulate --maneuver "$1" --dt 1e-300 --out f.csv
 echo "rc=$?" >&2
 cat f.csv
 rm -rf "$d"]] ${Q} "${D}/turn.maneuver")
# A failed run (bad record under stop) leaves the target as it was and no temporary file behind.
cli_case(failed_stream_keeps_file --stdout-is [[precious\nf.csv]] --stderr "rc=2"
         -- sh -c [[d=$(mktemp -d) && cd "$d" && echo precious > f.csv && printf '1,0,0,0\nx\n' | "$0" quat2euler --seq ZYX -o f.csv
 echo "rc=$?" >&2
 cat f.csv
 ls -A
 rm -rf "$d"]] ${Q})
cli_case(interrupted_stream_keeps_file --stdout-is [[precious\nf.csv]]
         -- sh -c [[d=$(mktemp -d) && cd "$d" && echo precious > f.csv && { (printf '1,0,0,0\n'
 sleep 5) | "$0" quat2euler --seq ZYX -o f.csv & } && sleep 1 && kill -TERM $(pgrep -n -f "quat2euler --seq ZYX -o f.csv") && sleep 1
 cat f.csv
 ls -A
 rm -rf "$d"]] ${Q})
cli_case(output_replaced_on_success --stdout-is [[0,0,0\nf.csv\n-rw-r-----]]
         -- sh -c [[d=$(mktemp -d) && cd "$d" && echo old > f.csv && chmod 640 f.csv && printf '1,0,0,0\n' | "$0" quat2euler --seq ZYX -o f.csv && cat f.csv && ls -A && ls -l f.csv | cut -c1-10
 rm -rf "$d"]] ${Q})
cli_case(output_through_symlink --stdout-is [[0,0,0\nl.csv -> t.csv]]
         -- sh -c [[d=$(mktemp -d) && cd "$d" && echo old > t.csv && ln -s t.csv l.csv && "$0" quat2euler --seq ZYX --format csv -o l.csv 1 0 0 0 && cat t.csv && ls -l l.csv | sed 's/.* l\.csv/l.csv/'
 rm -rf "$d"]] ${Q})

# --- 5: an input that cannot be read as a file: exit 2 with the reason, every command -----------------------
cli_bad(input_directory_stream "cannot read input file \"/\": Is a directory" --stdout-empty -- ${Q} region --input /)
cli_bad(input_directory_paper "cannot read input file \"/\": Is a directory" --stdout-empty -- ${Q} paper --seq ZYX --input /)
cli_bad(maneuver_directory "cannot read maneuver file \"/\": Is a directory" --stdout-empty -- ${Q} simulate --maneuver /)
cli_bad(maneuver_missing_reason "cannot open maneuver file \"/nonexistent/x\\.maneuver\": No such file or directory" --stdout-empty
        -- ${Q} simulate --maneuver /nonexistent/x.maneuver)

# --- 6: huge angles: degrees reduced modulo 360 exactly, as written --------------------------------------
cli_case(huge_angle_identity --stdout-is "1,0,0,0" -- ${Q} euler2quat --seq ZYX --format csv 415065367400364240076800 0 0)
cli_case(huge_angle_plus_90 --stdout-is "0.7071067811865476,0,0,0.7071067811865475" -- ${Q} euler2quat --seq ZYX --format csv 36000000000090 0 0)
cli_case(huge_angle_stream --stdout-is "1,0,0,0" --stdin-printf [[415065367400364240076800 0 0\n]] -- ${Q} euler2quat --seq ZYX)
cli_case(huge_angle_euler2euler --stdout-is "90,0,0" -- ${Q} euler2euler --from ZYX --to ZYX --format csv 36000000000090 0 0)
cli_case(huge_angle_paper --stdout "^ZYX,36000000000090,0,0,0\\.7071067811865476,0,0,0\\.7071067811865475,"
         -- ${Q} paper --seq ZYX --format csv --preset corrected 36000000000090 0 0)
cli_case(huge_angle_initial_euler --stdout "^0,0,0,0,0\\.7071067811865476,0,0,0\\.7071067811865475,"
         -- ${Q} simulate --maneuver "${D}/still.maneuver" --initial-euler ZYX 36000000000090 0 0 --duration 0)

# --- 7: argument rewriting: option values untouched, `--` ends the options, messages in order --------------
cli_case(option_value_untouched --stdout-is [[-.5x]]
         -- sh -c [[d=$(mktemp -d) && cd "$d" && "$0" euler2quat --seq ZYX -o -.5x 1 2 3 && ls -A
 rm -rf "$d"]] ${Q})
cli_case(negative_positionals --stdout-is "0.9999904807207345,0,0,-0.004363309284746571" -- ${Q} euler2quat --seq ZYX --format csv -.5 0 -0)
cli_bad(after_dashes_positional "field 1: \"--rad\" is not a number" --stdout-empty -- ${Q} euler2quat --seq ZYX -- --rad 1 2)
cli_bad(after_dashes_no_values "The following arguments were not expected: a b" --stdout-empty
        -- ${Q} simulate --maneuver "${D}/turn.maneuver" -- a b)
cli_bad(not_expected_in_order "The following arguments were not expected: --bogus --other$" --stdout-empty
        -- ${Q} euler2quat --seq ZYX 1 2 3 --bogus x --other)

# --- 8: --on-error nan rows have the columns of good rows, every command and format ------------------------------
foreach(fmt csv text json)
  cli_case(nan_row_columns_region_${fmt} --stdout-lines 2
           --stdin-printf [[1 0 0\n1 x 0\n]] -- sh -c [["$0" region --on-error nan --format "$1" | awk -F'[,]' -v fmt="$1" '
             fmt == "json" { n = gsub(/":/, "&")
 } fmt == "csv" { n = NF } fmt == "text" { n = split($0, a, " +") }
             NR == 1 { want = n } NR > 1 && n != want { print "columns " n " != " want
 exit 1 } { print }']] ${Q} ${fmt})
  cli_case(nan_row_columns_paper_${fmt} --stdout-lines 2
           --stdin-printf [[10 20 30\n1 x 0\n]] -- sh -c [["$0" paper --seq ZYX --on-error nan --format "$1" | awk -F'[,]' -v fmt="$1" '
             fmt == "json" { n = gsub(/":/, "&")
 } fmt == "csv" { n = NF } fmt == "text" { n = split($0, a, " +") }
             NR == 1 { want = n } NR > 1 && n != want { print "columns " n " != " want
 exit 1 } { print }']] ${Q} ${fmt})
  cli_case(nan_row_columns_quat2euler_${fmt} --stdout-lines 2
           --stdin-printf [[1 0 0 0\n1 x 0 0\n]] -- sh -c [["$0" quat2euler --seq ZYX --status --on-error nan --format "$1" | awk -F'[,]' -v fmt="$1" '
             fmt == "json" { n = gsub(/":/, "&")
 } fmt == "csv" { n = NF } fmt == "text" { n = split($0, a, " +") }
             NR == 1 { want = n } NR > 1 && n != want { print "columns " n " != " want
 exit 1 } { print }']] ${Q} ${fmt})
endforeach()
cli_case(nan_row_region_csv --stdout-is [[23,Axe(23),axis,1,0,0\nnan,error,error,nan,nan,nan]]
         --stdin-printf [[1 0 0\n0 0 0\n]] -- ${Q} region --on-error nan)
cli_case(nan_row_json_valid --stdout-not "nan|NaN|inf" --stdout [=["region":null]=]
         --stdin-printf [[1 0 0\n0 0 0\n]] -- ${Q} region --on-error nan --format json)

# --- 9: an over-long line under skip|nan is one bad record (constant memory) ------------------------------------
cli_case(huge_line_nan --stdout-is [[0,0,0\nnan,nan,nan\n0,0,0]] --stderr "line 2: longer than 1 MiB"
         --stdin-cmd [[echo 1,0,0,0 && head -c 3000000 /dev/zero | tr '\000' 1 && echo && echo 1,0,0,0]]
         -- ${Q} quat2euler --seq ZYX --on-error nan)
cli_case(huge_line_skip --stdout-is [[0,0,0\n0,0,0]] --stderr "1 bad record skipped"
         --stdin-cmd [[echo 1,0,0,0 && head -c 3000000 /dev/zero | tr '\000' 1 && echo && echo 1,0,0,0]]
         -- ${Q} quat2euler --seq ZYX --on-error skip)
cli_case(huge_line_last_skip --stdout-is [[0,0,0]] --stderr "1 bad record skipped"
         --stdin-cmd [[echo 1,0,0,0 && head -c 3000000 /dev/zero | tr '\000' 1]]
         -- ${Q} quat2euler --seq ZYX --on-error skip)

# --- 10: the maneuver parser follows the record tokenizer ---------------------------------------------------------
cli_bad(maneuver_plus_minus ":1: angle_deg is not a finite number: '\\+-90'" --stdout-empty
        -- sh -c [[f=$(mktemp) && printf '0,1,body,x,+-90\n' > "$f" && "$0" simulate --maneuver "$f"
 rc=$?
 rm -f "$f"
 exit $rc]] ${Q})
cli_case(maneuver_bom --stdout-lines 3 --stderr-empty
         -- sh -c [[f=$(mktemp) && printf '\357\273\2770,1,body,x,90\n' > "$f" && "$0" simulate --maneuver "$f" --duration 1 --dt 1
 rc=$?
 rm -f "$f"
 exit $rc]] ${Q})
cli_bad(maneuver_binary ":1: binary data" --stdout-empty
        -- sh -c [[f=$(mktemp) && printf '0,1,body,x,9\000\001\n' > "$f" && "$0" simulate --maneuver "$f"
rc=$?
rm -f "$f"
exit $rc]] ${Q})
cli_bad(maneuver_escaped_echo [=[:1: unknown frame 'b\\xc3\\xa9dy']=] --stdout-empty
        -- sh -c [[f=$(mktemp) && printf '0,1,b\303\251dy,x,9\n' > "$f" && "$0" simulate --maneuver "$f"
 rc=$?
 rm -f "$f"
 exit $rc]] ${Q})

# --- 11: the smaller ones -------------------------------------------------------------------------------------------
cli_bad(matrix_tol_hex "--tol \"0x1p-3\": not a number" --stdout-empty -- ${Q} matrix2quat --tol 0x1p-3 1 0 0 0 1 0 0 0 1)
cli_bad(matrix_tol_blank "--tol \" 1\": not a number" --stdout-empty -- sh -c [["$0" matrix2quat --tol " 1" 1 0 0 0 1 0 0 0 1]] ${Q})
cli_bad(matrix_tol_empty "--tol \"\": not a number" --stdout-empty -- sh -c [["$0" matrix2quat --tol "" 1 0 0 0 1 0 0 0 1]] ${Q})
# A live feed: the first row shows while the input is still open (flush on a stall / 100 ms).
cli_case(stream_flush_on_stall --stdout-is "0,0,0"
         -- sh -c [[(printf '1,0,0,0\n'
 sleep 4
 printf '1,0,0,0\n') | "$0" quat2euler --seq ZYX | timeout 2 head -n 1]] ${Q})
# 100000 overlapping commands: the schedule is O(n log n) (quadratic took 17 s).
cli_case(simulate_many_commands --stdout-lines 4
         -- sh -c [[f=$(mktemp) && awk 'BEGIN { i = 0
  while (i < 100000) { printf "%d,%d,body,%s,1\n", i % 50, 100 + i % 50, substr("xyz", i % 3 + 1, 1)
  i++ } }' > "$f" && "$0" simulate --maneuver "$f" --dt 100 --duration 200
rc=$?
rm -f "$f"
exit $rc]] ${Q})
set_tests_properties(cli.simulate_many_commands PROPERTIES TIMEOUT 20)
# === integrate, rigid-body (kinematics round 2) =================================================
# Reference data: tools/gen/gen_kinematics_cli_reference.py (closed-form coning; scipy's
# Jacobi elliptic functions for the Dzhanibekov flip).
set(CONING_Q0 0.9990482215818578 0 0.043619387365336 0)
set(INTEGRATE_HEADER "t,qw,qx,qy,qz,a1,a2,a3,status")
set(RIGID_HEADER "t,qw,qx,qy,qz,wx,wy,wz,hx,hy,hz,energy,a1,a2,a3,status")
foreach(cmd integrate rigid-body)
  cli_case(help_${cmd} --stdout "Example" --stdout "quatregion ${cmd}" --stderr-empty -- ${Q} ${cmd} --help)
endforeach()
cli_case(integrate_help_methods --stdout "magnus4" --stdout "coning3" --stdout "coning2" --stdout "expmap"
         -- ${Q} integrate --help)
cli_case(integrate_header --stdout-is "${INTEGRATE_HEADER}" --stdin-printf [[0,0,0,45\n1,0,0,45\n]]
         -- sh -c [["$0" integrate | head -n 1]] ${Q})
cli_case(integrate_constant_rate --compare "${D}/integrate_constant_45.csv" 1e-12 --stdin-printf [[0,0,0,45\n1,0,0,45\n2,0,0,45\n]]
         -- sh -c [["$0" integrate | sed 1d | cut -d, -f1-8]] ${Q})
cli_case(integrate_header_and_comments_in_input --stdout-lines 3 --stdin-printf [[# gyro log\nt,x,y,z\n0,0,0,45\n\n1,0,0,45\n]]
         -- ${Q} integrate)
cli_case(integrate_coning_rates --compare "${D}/coning_attitude.csv" 1e-7
         -- sh -c [["$0" integrate --rates "$1" --initial-quat 0.9990482215818578 0 0.043619387365336 0 | sed -n -e 2p -e 52p -e 102p -e 152p -e 202p | cut -d, -f1-5]]
            ${Q} "${D}/coning_rates.csv")
foreach(m coning3 coning2)
  cli_case(integrate_coning_increments_${m} --compare "${D}/coning_attitude.csv" 1e-6
           -- sh -c [["$0" integrate --kind increment --method "$2" --rates "$1" --initial-quat 0.9990482215818578 0 0.043619387365336 0 | sed -n -e 2p -e 52p -e 102p -e 152p -e 202p | cut -d, -f1-5]]
              ${Q} "${D}/coning_increments.csv" ${m})
endforeach()
cli_case(integrate_rad_inertial --stdout "^1,0\\.8775825618903728[0-9]*,0\\.479425538604203[0-9]*,0,0,"
         --stdin-printf [[0,1,0,0\n1,1,0,0\n]] -- ${Q} integrate --rad --frame inertial --seq XYZ)
cli_case(integrate_initial_euler --stdout "^0,0\\.965925826289068[0-9]*,0,0,0\\.258819045102520[0-9]*,(30|29\\.99999999999999[0-9]*|30\\.00000000000000[0-9]*),0,0,regular$"
         --stdin-printf [[0,0,0,0\n1,0,0,0\n]] -- ${Q} integrate --initial-euler ZYX 30 0 0)
cli_case(integrate_json --stdout-lines 2 --stdout [=[^\{"t":1,"qw":0\.92387953251128[0-9]*,.*"status":"regular"\}$]=]
         --stdin-printf [[0,0,0,45\n1,0,0,45\n]] -- ${Q} integrate --format json)
cli_bad(integrate_time_not_increasing "<stdin>: line 3, field 1 \\(t\\): time does not increase" --stdout-lines 3
        --stdin-printf [[0,0,0,1\n1,0,0,1\n1,0,0,1\n]] -- ${Q} integrate)
cli_bad(integrate_nan "<stdin>: line 2, field 3: \"nan\" is not a finite number" --stdin-printf [[0,0,0,1\n1,0,nan,1\n]]
        -- ${Q} integrate)
cli_bad(integrate_inf_time "line 2, field 1: \"inf\" is not a finite number" --stdin-printf [[0,0,0,1\ninf,0,0,1\n]]
        -- ${Q} integrate)
cli_bad(integrate_fields "line 1, expected 4 numbers \\(t x y z\\), found 3" --stdin-printf [[0,0,1\n]] -- ${Q} integrate)
cli_bad(integrate_gap "line 3, field 1 \\(t\\): the step 5 s is more than --max-gap 1 s"
        --stdin-printf [[0,0,0,1\n1,0,0,1\n6,0,0,1\n]] -- ${Q} integrate --max-gap 1)
cli_bad(integrate_first_increment "line 1, fields 2-4: the first increment must be 0 0 0" --stdout-empty
        --stdin-printf [[0,0,0,1\n1,0,0,1\n]] -- ${Q} integrate --kind increment)
cli_bad(integrate_method_kind "--method \"coning3\" does not take --kind rate samples" --stdout-empty
        --stdin-printf [[0,0,0,1\n]] -- ${Q} integrate --method coning3)
cli_bad(integrate_bad_method "--method \"rk9\": use magnus4 or expmap" --stdout-empty -- ${Q} integrate --method rk9)
cli_bad(integrate_bad_kind "--kind \"rates\": use rate or increment" --stdout-empty -- ${Q} integrate --kind rates)
cli_bad(integrate_bad_frame "--frame \"world\": use body or inertial" --stdout-empty -- ${Q} integrate --frame world)
cli_bad(integrate_empty "<stdin>: no samples" --stdout-empty -- ${Q} integrate)
cli_bad(integrate_missing_file "cannot open rates file" --stdout-empty -- ${Q} integrate --rates /nonexistent/gyro.csv)
cli_bad(integrate_both_initial "--initial-euler or --initial-quat, not both" --stdout-empty
        -- ${Q} integrate --initial-quat 1 0 0 0 --initial-euler ZYX 1 2 3)

cli_case(rigid_body_header --stdout-is "${RIGID_HEADER}"
         -- sh -c [["$0" rigid-body --inertia 1 2 2.5 --omega 0 0 1 --duration 0.1 | head -n 1]] ${Q})
cli_case(rigid_body_rows --stdout-lines 102 -- ${Q} rigid-body --inertia 1 2 2.5 --omega 10 0 0 --duration 1 --dt 0.01)
foreach(m rk4 lgvi)
  if(m STREQUAL "rk4")
    set(_tol 1e-6)
  else()
    set(_tol 2e-2)
  endif()
  cli_case(rigid_body_dzhanibekov_${m} --compare "${D}/dzhanibekov_omega.csv" ${_tol}
           -- sh -c [["$0" rigid-body --inertia 10 20 26 --omega 1 15 1 --rad --duration 3 --dt 0.0005 --method "$1" | awk -F, 'NR > 1 && (NR - 2) % 1000 == 0 {print $1 "," $6 "," $7 "," $8}']]
              ${Q} ${m})
endforeach()
# Constant body torque about a principal axis from rest: w3 = tau t / I3, energy (tau t)^2 / (2 I3).
cli_case(rigid_body_constant_torque --stdout-is "2,0,0,1,4,2"
         -- sh -c [[f=$(mktemp) && trap 'rm -f "$f"' EXIT && printf '# t_start,t_end,frame,mx,my,mz\n0,10,body,0,0,2\n' > "$f" && "$0" rigid-body --inertia 2 3 4 --omega 0 0 0 --rad --torque "$f" --duration 2 --dt 0.5 | tail -n 1 | cut -d, -f1,6-8,11-12 && rm -f "$f"]] ${Q})
cli_case(rigid_body_inertial_torque --stdout "^2,.*,0,0,1,0,0,4,2,"
         -- sh -c [[f=$(mktemp) && trap 'rm -f "$f"' EXIT && printf '0,10,inertial,0,0,2\n' > "$f" && "$0" rigid-body --inertia 2 3 4 --omega 0 0 0 --rad --torque "$f" --duration 2 --dt 0.5 --method lgvi | tail -n 1 && rm -f "$f"]] ${Q})
cli_case(rigid_body_json --stdout-lines 3 --stdout [=[^\{"t":0,"qw":1,.*"energy":.*"status":"regular"\}$]=]
         -- ${Q} rigid-body --inertia 1 2 2.5 --omega 10 0 0 --duration 0.02 --format json)
cli_case(rigid_body_products --stdout "^0,1,0,0,0,0,0,1,0\\.5,0,3," -- ${Q} rigid-body --inertia 2 2 3 --products 0 0.5 0 --omega 0 0 1 --rad --duration 0)
cli_bad(rigid_body_triangle "break the triangle inequality" --stdout-empty -- ${Q} rigid-body --inertia 1 1 3 --omega 0 0 1 --duration 1)
cli_bad(rigid_body_not_pd "not positive definite" --stdout-empty -- ${Q} rigid-body --inertia 1 1 1 --products 2 0 0 --omega 0 0 1 --duration 1)
cli_bad(rigid_body_negative "not positive definite" --stdout-empty -- ${Q} rigid-body --inertia -1 2 2 --omega 0 0 1 --duration 1)
cli_bad(rigid_body_nan_omega "--omega \"nan\": not a finite number" --stdout-empty -- ${Q} rigid-body --inertia 1 2 2 --omega nan 0 1 --duration 1)
cli_bad(rigid_body_bad_method "--method \"euler\": use rk4 or lgvi" --stdout-empty -- ${Q} rigid-body --inertia 1 2 2 --omega 0 0 1 --duration 1 --method euler)
cli_bad(rigid_body_bad_dt "--dt \"0\": must be > 0" --stdout-empty -- ${Q} rigid-body --inertia 1 2 2 --omega 0 0 1 --duration 1 --dt 0)
cli_bad(rigid_body_no_duration "--duration is required" --stdout-empty -- ${Q} rigid-body --inertia 1 2 2 --omega 0 0 1)
cli_bad(rigid_body_torque_frame "line 2, field 3 \\(frame\\): \"world\": use body or inertial" --stdout-empty
        -- sh -c [[f=$(mktemp) && trap 'rm -f "$f"' EXIT && printf '0,1,body,0,0,1\n0,1,world,0,0,1\n' > "$f" && "$0" rigid-body --inertia 1 2 2 --omega 0 0 1 --duration 1 --torque "$f"]] ${Q})
cli_bad(rigid_body_torque_fields "line 1: expected 6 fields \\(t_start,t_end,frame,mx,my,mz\\), found 5" --stdout-empty
        -- sh -c [[f=$(mktemp) && trap 'rm -f "$f"' EXIT && printf '0,1,body,0,0\n' > "$f" && "$0" rigid-body --inertia 1 2 2 --omega 0 0 1 --duration 1 --torque "$f"]] ${Q})
cli_bad(rigid_body_torque_nan "line 1, field 5 \\(my\\): \"nan\" is not a finite number" --stdout-empty
        -- sh -c [[f=$(mktemp) && trap 'rm -f "$f"' EXIT && printf '0,1,body,0,nan,1\n' > "$f" && "$0" rigid-body --inertia 1 2 2 --omega 0 0 1 --duration 1 --torque "$f"]] ${Q})
cli_bad(rigid_body_torque_order "line 1, field 2 \\(t_end\\): must be after t_start" --stdout-empty
        -- sh -c [[f=$(mktemp) && trap 'rm -f "$f"' EXIT && printf '2,1,body,0,0,1\n' > "$f" && "$0" rigid-body --inertia 1 2 2 --omega 0 0 1 --duration 1 --torque "$f"]] ${Q})
cli_bad(rigid_body_torque_missing "cannot open torque file" --stdout-empty
        -- ${Q} rigid-body --inertia 1 2 2 --omega 0 0 1 --duration 1 --torque /nonexistent/t.csv)
# A torque so large that the state overflows: rows stay finite, the run stops naming the time.
cli_bad(rigid_body_overflow "the state stopped being finite after t = [0-9.e+-]+ s" --stdout-not "nan|inf"
        -- sh -c [[f=$(mktemp) && trap 'rm -f "$f"' EXIT && printf '0,100,body,1e300,1e300,0\n' > "$f" && "$0" rigid-body --inertia 1 2 2.5 --omega 0 0 1 --duration 100 --dt 1 --torque "$f"]] ${Q})
cli_case(rigid_body_torque_header --stdout-is "2,0,0,1,4,2"
         -- sh -c [[f=$(mktemp) && trap 'rm -f "$f"' EXIT && printf 't_start,t_end,frame,mx,my,mz\n0,10,Body,0,0,2\n' > "$f" && "$0" rigid-body --inertia 2 3 4 --omega 0 0 0 --rad --torque "$f" --duration 2 --dt 0.5 | tail -n 1 | cut -d, -f1,6-8,11-12]] ${Q})

# --- unit tests of the CLI's number text (src/cli/numbers.cmake), Catch2 ----------------------
function(cli_unit_test name source)
  add_executable(${name} ${source})
  target_include_directories(${name} PRIVATE "${PROJECT_SOURCE_DIR}/src/cli")
  target_link_libraries(${name} PRIVATE quatregion::quatregion quatregion_catch_main
                        quatregion_cli_numbers $<TARGET_NAME_IF_EXISTS:quatregion_dev_flags>)
  add_test(NAME ${name} COMMAND ${name} --rng-seed time)
  set_tests_properties(${name} PROPERTIES LABELS cli TIMEOUT 300)
endfunction()
# The shortest printing against std::to_chars (src/cli/shortest.hpp): built where the CLI
# prints with Dragonbox (otherwise shortest_chars is std::to_chars itself).
if(QUATREGION_CLI_DRAGONBOX)
  cli_unit_test(cli_shortest_test shortest_test.cpp)
endif()
# The record reader against std::from_chars (src/cli/fast_number.hpp): built in every
# configuration; without fast_float the reader is std::from_chars, and the record comparison
# still checks the CLI's parse_record against the library's.
cli_unit_test(cli_fast_number_test fast_number_test.cpp)
