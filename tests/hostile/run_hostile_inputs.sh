#!/usr/bin/env bash
# Hostile inputs against the vbi binary: every case must end in a clear one-line error (exit 2 or
# 3), never a crash (a signal), a hang (over the time limit), a success on nonsense, or a partial
# file left behind. Prints one row per case and the totals as a markdown table (docs/guide/reliability.md). Usage: tests/hostile/run_hostile_inputs.sh [path/to/vbi]
set -uo pipefail
vbi=${1:-build/release/vbi}
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
printf 'x_m,elevation_m\n0,0\n1,0\n' > short_road.csv
printf 'x_m,elevation_m\n0,0\nabc,1\n' > bad_road.csv
printf 'x_m,factor\n0,1\n5,\n15,1\n' > gap_profile.csv
printf 'x_m,factor\n0,1\n10,0.8\n' > short_profile.csv
printf 'x_m,factor\n0,1\n7,-0.5\n15,1\n' > negative_profile.csv
printf 'x_m,speed_m_s\n0,20\n' > one_row_speed.csv
printf 'x_m,speed_m_s\n0,20\n10,abc\n' > bad_speed.csv
printf 'x_m,speed_m_s\n0,20\n10,18\n10,15\n' > repeated_speed.csv
printf 'x_m,speed_m_s\n0,20\n10,0\n' > zero_speed.csv
printf 'x_m,elevation_m\n0,20\n10,15\n' > wrong_header_speed.csv
printf 'x_m,speed_m_s\n0,20\n15,15\n' > good_speed.csv
printf '\x00\x01\x02binary' > binary.ini
printf '[bridge]\nspans = 15\nspans = 16\n' > twice.ini
printf '[bridge]\ncolour = red\n' > unknown.ini
head -c 100000 /dev/zero | tr '\0' 'a' > long_value.txt
# Multibody vehicle files (vehicle.model = file): a good one, and each fault in one copy.
cp "$here/../support/two_body_vehicle.ini" good_vehicle.ini
sed 's/^x = -3.5$/x = -20/' good_vehicle.ini > hinge_outside.ini
sed 's/^body = trailer$/body = dolly/' good_vehicle.ini > wheel_unattached.ini
sed 's/^mass = 20000$/mass = -20000/' good_vehicle.ini > negative_mass.ini
sed 's/^suspension_stiffness = 4e5$/suspension_stiffness = -4e5/' good_vehicle.ini > negative_stiffness.ini
sed '/^\[axle.rear\]/,$d' good_vehicle.ini > mechanism.ini
sed 's/^x = -9$/x = -14.9/; s/^x = -13$/x = -4/' good_vehicle.ini | sed 's/^rear = -15$/rear = -15/' > lifting_axle.ini
sed 's/^\[hinge.fifth\]$/[joint.fifth]/' good_vehicle.ini > unknown_section.ini
sed 's/^tyre_stiffness = 1.75e6$/tyre_stifness = 1.75e6/' good_vehicle.ini > misspelt_key.ini
sed 's/^mass = 700$/mass = heavy/' good_vehicle.ini > bad_number.ini
mkdir -p bad_part empty_part && echo garbage > bad_part/keys.json
mkfifo fifo  # a FIFO as a vehicle file would block a reader forever
# Study parts whose records were damaged: a journal without checksums (a vbi before them), a kept
# history whose stored bytes were overwritten; vbi merge refuses each in one line naming it.
part_keys="--road.profile iso8608 --vehicle.start -20 --ensemble.damping_ratios 0,0.05 --ensemble.signals axle1_acc --ensemble.profiles 2 --ensemble.keep_histories true --ensemble.history_compression 0"
# shellcheck disable=SC2086
"$vbi" study $part_keys --part 1/1 --out unchecked_part > /dev/null 2>&1
sed -i 's/,"crc32":"[0-9a-f]*"}$/}/' unchecked_part/journal.jsonl
# shellcheck disable=SC2086
"$vbi" study $part_keys --part 1/1 --out damaged_history_part > /dev/null 2>&1
printf 'damaged!' | dd of="$(ls damaged_history_part/histories/*.h5 | head -n 1)" bs=1 seek=20000 conv=notrunc 2> /dev/null
printf 'x_m,elevation_m\n-50,0\n100,0\n200,0.001\n' > covering_road.csv
not_utf8=$'\xff\xfe.csv'  # a file name that is not UTF-8 (run.json is)
cp covering_road.csv "$not_utf8"
sed 's/^mass = 20000$/mass = 1e308/' good_vehicle.ini > heavy_body.ini
# 10^5 axles (dense vehicle matrices of 80 GB) and 1000 condition levels (a plan past 10 MiB).
awk 'BEGIN { printf "[vehicle]\nmodel = multi_axle\naxle_offsets = 50"; for (i = 1; i < 100000; i++) printf ",%g", 50 - 0.001 * i; print "" }' > many_axles.ini
awk 'BEGIN { printf "[study]\ncondition = bridge.damping_ratio\nlevels = 0"; for (i = 1; i < 1000; i++) printf " | %g", i * 1e-4; print "" }' > many_levels.ini
cases=(
  "run --bridge.spans -15"
  "run --bridge.spans 0"
  "run --bridge.spans abc"
  "run --bridge.spans 15,,15"
  "run --bridge.spans 15,"
  "run --solver.dt 1e3"
  "run --solver.end 1e-12"
  "run --vehicle.speed 1e308"
  "run --psd.n_fft 1000000000000 --output.psd axle1_acc"
  "run --vehicle.model file --vehicle.file /dev/zero"
  "run --vehicle.model file --vehicle.file fifo"
  "run --bridge.table /dev/zero"
  "run --road.profile file --road.file /dev/zero"
  "run --bridge.youngs_modulus 0x1p35"
  "run --bridge.elements_per_span 0xF"
  "run --bridge.damping_modes 1,4294967298"
  "run --bridge.elements_per_span 0"
  "run --bridge.elements_per_span 4294967316"
  "run --bridge.elements_per_span 10000000"
  "run --bridge.youngs_modulus nan"
  "run --bridge.youngs_modulus 1e400"
  "run --bridge.damping_ratio 1"
  "run --bridge.damping_modes 1,1"
  "run --bridge.damping_modes 1,999"
  "run --bridge.damage 20:30:0.5"
  "run --bridge.damage 9:6:0.5"
  "run --bridge.damage 6:9:0"
  "run --bridge.damage 6:9:1e-300"
  "run --vehicle.model bicycle"
  "run --vehicle.model file"
  "run --vehicle.model file --vehicle.file no_such_vehicle.ini"
  "run --vehicle.model file --vehicle.file hinge_outside.ini"
  "run --vehicle.model file --vehicle.file wheel_unattached.ini"
  "run --vehicle.model file --vehicle.file negative_mass.ini"
  "run --vehicle.model file --vehicle.file negative_stiffness.ini"
  "run --vehicle.model file --vehicle.file mechanism.ini"
  "run --vehicle.model file --vehicle.file lifting_axle.ini"
  "run --vehicle.model file --vehicle.file unknown_section.ini"
  "run --vehicle.model file --vehicle.file misspelt_key.ini"
  "run --vehicle.model file --vehicle.file bad_number.ini"
  "run --vehicle.model file --vehicle.file binary.ini"
  "run --vehicle.file good_vehicle.ini"
  "run --vehicle.model tractor_semitrailer --vehicle.body_mass 5000"
  "run --vehicle.model tandem_truck --vehicle.tyre_stiffness 1e6"
  "run --vehicle.speed 0"
  "run --vehicle.speed -20"
  "run --vehicle.start 25"
  "run --vehicle.model moving_force --vehicle.start 5"
  "run --vehicle.acceleration -10"
  "run --vehicle.acceleration -9 --solver.end 3"
  "run --vehicle.acceleration 1 --output.psd axle_difference"
  "run --vehicle.speed_profile no_such.csv"
  "run --vehicle.speed_profile one_row_speed.csv"
  "run --vehicle.speed_profile bad_speed.csv"
  "run --vehicle.speed_profile repeated_speed.csv"
  "run --vehicle.speed_profile zero_speed.csv"
  "run --vehicle.speed_profile wrong_header_speed.csv"
  "run --vehicle.speed_profile good_speed.csv --vehicle.speed 20"
  "run --vehicle.speed_profile good_speed.csv --vehicle.acceleration -2"
  "run --vehicle.speed_profile good_speed.csv --output.psd axle_difference"
  "ensemble --vehicle.speed_profile good_speed.csv"
  "run --traffic.speeds 20,25 --traffic.starts -20,-40,-60"
  "run --traffic.directions sideways --traffic.starts 40"
  "run --traffic.models moving_force --traffic.starts -20"
  "run --vehicle.model moving_force --traffic.models half_car --traffic.starts -20"
  "run --traffic.count -1"
  "run --traffic.count 1.5 --traffic.starts -20"
  "run --traffic.count 3 --traffic.starts -20,-40"
  "run --traffic.models half_car"
  "run --traffic.count 1 --traffic.headway 2"
  "run --traffic.count 1 --traffic.headway -20"
  "run --traffic.forces 1e5 --traffic.starts -20"
  "run --vehicle.model moving_force --traffic.starts 5"
  "run --vehicle.model moving_force --traffic.starts 10 --traffic.directions backward"
  "run --traffic.starts -20 --traffic.start_times -1"
  "run --traffic.starts -20 --traffic.speeds 0"
  "run --traffic.starts -20 --traffic.models multi_axle"
  "run --traffic.starts -20 --traffic.accelerations -20"
  "run --traffic.starts -6 --traffic.directions backward"
  "run --traffic.starts nan"
  "ensemble --study.axis.traffic.count 0|x"
  "ensemble --study.axis.traffic.headway 20|-5 --traffic.count 1"
  "study --study.condition vehicle.speed_profile --study.levels none|good_speed.csv"
  "run --vehicle.axle_mass 700,700,700"
  "run --vehicle.axle_offsets -1,1"
  "run --vehicle.model multi_axle"
  "run --vehicle.tyre_stiffness 0"
  "run --road.profile iso8608 --road.class Z"
  "run --road.profile iso8608 --road.n_min 5"
  "run --road.profile iso8608 --road.n_min 1e-9"
  "run --road.profile file"
  "run --road.profile file --road.file no_such.csv"
  "run --road.profile file --road.file short_road.csv"
  "run --road.profile file --road.file bad_road.csv"
  "run --road.profile file --road.file ."
  "run --solver.dt 0"
  "run --solver.dt -1"
  "run --solver.end 1e308"
  "run --solver.end soon"
  "run --solver.theta 1.2"
  "run --solver.integrator euler"
  "run --solver.integrator newmark --solver.newmark_beta 0 --solver.dt 2.7e-5 --vehicle.tyre_stiffness 3.5e12"
  "run --solver.integrator newmark --solver.newmark_beta 0.1666666667 --solver.dt 0.01"
  "run --solver.integrator ida --solver.rtol 0"
  "run --output.psd wheel_spin"
  "run --vehicle.model quarter_car --output.psd axle_difference"
  "run --psd.n_fft 1"
  "run --psd.n_fft 16 --output.psd axle1_acc"
  "run --solver.dt 0.08 --output.psd axle1_acc"
  "run my.ini"
  "run --config ."
  "run --config /dev/zero"
  "run --config binary.ini"
  "run --config twice.ini"
  "run --config unknown.ini"
  "run --bridge.spans $(cat long_value.txt)"
  "run --max-memory 0"
  "run --frobnicate"
  "frobnicate"
  "modes --count 0"
  "modes --count 3000000000"
  "ensemble --ensemble.profiles 0"
  "ensemble --ensemble.profiles 100000000000"
  "ensemble --ensemble.damping_ratios 0.03"
  "ensemble --ensemble.damping_ratios 0.05,0"
  "ensemble --ensemble.vehicles moving_force"
  "ensemble --ensemble.signals wheel_spin"
  "ensemble --ensemble.road_classes A,B"
  "ensemble --vehicle.speed 2"
  "ensemble --resume"
  "run --road.profile file --road.file binary.ini"
  "ensemble --threads 0"
  "ensemble --solver.end 1"
  "ensemble --study.axis.vehicle.sped 10|20"
  "ensemble --study.axis.vehicle.speed 10|-20"
  "ensemble --study.axis.vehicle.speed 10||20"
  "ensemble --study.axis.vehicle.speed"
  "ensemble --study.axis.study.seed 1|2"
  "ensemble --study.condition bridge.damage --study.levels none"
  "ensemble --study.condition bridge.damage"
  "ensemble --study.condition colour --study.levels a|b"
  "ensemble --study.condition bridge.damage --study.levels none|7.1:7.0:0.8"
  "run --bridge.supports 0:pinned,20:pinned"
  "run --bridge.supports 0:pinned,0:clamped,15:pinned"
  "run --bridge.supports 7.5:pinned"
  "run --bridge.supports 0:free:fixed"
  "run --bridge.supports 0:free:free,15:pinned"
  "run --bridge.supports 0:hinged,15:pinned"
  "run --bridge.supports 0:-5:free,15:pinned"
  "run --bridge.support_damage 1:vertical:0.5"
  "run --bridge.supports 0:1e9:free,15:pinned --bridge.support_damage 1:vertical:0"
  "run --bridge.support_damage 3:vertical:0.5"
  "run --bridge.mass_damage 6:9:0"
  "run --bridge.damage 6:9:-1"
  "run --bridge.stiffness_profile gap_profile.csv"
  "run --bridge.stiffness_profile short_profile.csv"
  "run --bridge.mass_profile negative_profile.csv"
  "run --bridge.stiffness_profile no_such.csv"
  "run --bridge.preset tbeam_99m"
  "run --bridge.table no_such.csv --bridge.preset x"
  "run --output.sensors 20"
  "run --output.sensors mid:-1"
  "run --output.sensors 1x:5"
  "run --output.sensors a:5,a:6"
  "run --output.sensors 5 --output.sensor_quantities strain"
  "run --output.sensors 5 --output.sensor_quantities torque"
  "ensemble --study.condition bridge.damage --study.levels none|none"
  "ensemble --study.draw.vehicle.body_mass normal(16200,-3)"
  "ensemble --study.draw.vehicle.body_mass gamma(2,3)"
  "ensemble --study.draw.vehicle.body_mass truncated_normal(0,1,8,9)"
  "ensemble --study.draw.vehicle.body_mass normal(16200"
  "ensemble --study.scatter.vehicle.body_mass normal(0,100)"
  "ensemble --study.noise.axle9_acc 0.1"
  "ensemble --study.noise.acc -1"
  "ensemble --study.noise_density.acc nan"
  "ensemble --study.band 6:4"
  "ensemble --study.sampling_rate 5000"
  "ensemble --study.anti_alias 600"
  "ensemble --study.crossings 0"
  "ensemble --study.target_auc 0.4"
  "ensemble --study.signals contact9_acc"
  "study --part 0/3"
  "study --part 4/3"
  "study --part 1/x"
  "study --part 2"
  "study --indices 5-2"
  "study --indices 99999999"
  "study --indices 1,,2"
  "study --part 1/2 --indices 3"
  "merge"
  "merge no_such_folder"
  "merge empty_part"
  "merge bad_part"
  "merge unchecked_part"
  "merge damaged_history_part"
  "run --road.profile file --road.file $not_utf8"
  "run --config many_axles.ini"
  "run --road.profile file --road.file covering_road.csv --road.dx 1e-9"
  "run --road.profile iso8608 --road.footprint 1e308"
  "run --road.profile iso8608 --road.psd_level 1e308"
  "run --solver.theta 1e308"
  "run --vehicle.tyre_stiffness 1e16"
  "run --vehicle.body_mass 1e308"
  "run --vehicle.axle_mass 1e308"
  "run --vehicle.model file --vehicle.file heavy_body.ini"
  "run --vehicle.tyre_stiffness 1e14"
  "study --config many_levels.ini --max-memory 0.01"
)
n=0; clear=0; crash=0; hang=0; partial=0; accepted=0; long_message=0
printf '| # | input | exit | first line |\n|---|---|---|---|\n' > cases.md
for c in "${cases[@]}"; do
  n=$((n + 1))
  rm -rf out
  # shellcheck disable=SC2086
  timeout 60 "$vbi" $c --out out > stdout.txt 2> stderr.txt < /dev/null
  status=$?
  if [[ $c == "modes"* ]]; then timeout 60 "$vbi" $c > stdout.txt 2> stderr.txt; status=$?; fi
  line=$(head -c 300 stderr.txt | head -n 1 | tr -d '\000' | tr '|' '/')
  lines=$(wc -l < stderr.txt)
  if (( status == 124 )); then hang=$((hang + 1)); verdict="HANG"
  elif (( status > 128 )); then crash=$((crash + 1)); verdict="CRASH"
  elif (( status == 0 )); then accepted=$((accepted + 1)); verdict="ACCEPTED"
  elif (( status == 2 || status == 3 )) && (( lines == 1 )); then clear=$((clear + 1)); verdict="clear"
  else verdict="UNCLEAR"; fi
  (( $(wc -c < stderr.txt) > 2000 )) && long_message=$((long_message + 1))
  if [[ -d out ]] && find out -name '*partial*' | grep -q .; then partial=$((partial + 1)); verdict="$verdict+PARTIAL"; fi
  printf '| %d | `%.80s` | %d %s | %s |\n' "$n" "$c" "$status" "$verdict" "${line:0:160}" >> cases.md
done
cat cases.md
echo
echo "| inputs tried | clear errors | crashes | hangs | accepted nonsense | partial files | messages over 2 kB |"
echo "|---|---|---|---|---|---|---|"
echo "| $n | $clear | $crash | $hang | $accepted | $partial | $long_message |"
(( clear == n && partial == 0 && long_message == 0 ))
