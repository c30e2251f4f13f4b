# Functions of scripts/test-ros (sourced; expects $work, $pkg, $py, $prefix, fail, step).
# Every process is started by spawn (PID recorded in $pids) and stopped by PID with SIGINT.

declare -A pid_of=()

# spawn NAME CMD… — runs CMD in the background, output in $work/logs/NAME.log.
spawn() {
    local name="$1"
    shift
    mkdir -p "$work/logs"
    "$@" >"$work/logs/$name.log" 2>&1 &
    pids+=("$!")
    pid_of[$name]=$!
}

# stop NAME — SIGINT, then up to 15 s for the process to end (SIGTERM / SIGKILL after that,
# which fails the test: everything must stop on SIGINT).
stop() {
    local pid="${pid_of[$1]:-}" i
    [ -n "$pid" ] || return 0
    kill -INT "$pid" 2>/dev/null || true
    for i in $(seq 150); do
        kill -0 "$pid" 2>/dev/null || break
        sleep 0.1
    done
    if kill -0 "$pid" 2>/dev/null; then
        kill -KILL "$pid" 2>/dev/null || true
        wait "$pid" 2>/dev/null || true
        fail "$1 (pid $pid) did not stop on SIGINT within 15 s"
    fi
    wait "$pid" 2>/dev/null || true
    unset "pid_of[$1]"
}

cleanup() {
    local rc=$? i
    for ((i = ${#pids[@]} - 1; i >= 0; i--)); do
        kill -INT "${pids[$i]}" 2>/dev/null || true
    done
    sleep 1
    for i in "${pids[@]}"; do kill -KILL "$i" 2>/dev/null || true; done
    if [ "$rc" != 0 ] || [ "${OCTOSLAM_TEST_ROS_KEEP:-0}" = 1 ]; then
        echo "test-ros: scratch directory kept: $work (logs in $work/logs)"
    else
        rm -rf "$work"
    fi
}

start_roscore() {
    local port
    port="$($py -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')"
    export ROS_MASTER_URI="http://127.0.0.1:$port" ROS_HOSTNAME=localhost ROS_HOME="$work/ros_home"
    unset ROS_IP
    step "roscore on $ROS_MASTER_URI (ROS_HOME $ROS_HOME)"
    spawn roscore roscore -p "$port"
    for _ in $(seq 300); do
        $py -c 'import rosgraph, sys; sys.exit(0 if rosgraph.is_master_online() else 1)' 2>/dev/null && return 0
        sleep 0.1
    done
    fail "roscore did not come up"
}

stop_roscore() { stop roscore; }

use_catkin_env() {
    export ROS_PACKAGE_PATH="$work/ws/src"
    export CMAKE_PREFIX_PATH="$work/ws/devel:$prefix"
    export PYTHONPATH="$work/ws/devel/lib/python3/dist-packages"
    node_bin="$work/ws/devel/lib/octoslam_ros/octoslam_node"
}

use_prefix_env() {
    export ROS_PACKAGE_PATH="$work/ros-prefix/share"
    export CMAKE_PREFIX_PATH="$work/ros-prefix:$prefix"
    export PYTHONPATH="$work/ros-prefix/lib/python3/dist-packages"
    node_bin="$work/ros-prefix/lib/octoslam_ros/octoslam_node"
}

cpu_ticks() { awk '{print $14 + $15}' "/proc/$1/stat"; }

# run_slam nodelet|node BAG RATE NAME CONFIG — starts octoslam (manager + nodelet, or the node),
# records /pose, plays BAG at RATE, checks the map topics / save_map / reset while it runs
# (flight runs), then stops everything it started. Results in $work/runs/NAME/.
run_slam() {
    local kind="$1" bag="$2" rate="$3" name="$4" config="$5" d="$work/runs/$4" slam
    local extra=("${@:6}")  # more private parameters, e.g. _map_kind:=sdf
    mkdir -p "$d"
    # A scan waits for IMU/altitude readings at or after its stamp (up to 1 s of scan stamps or
    # 2 s wall clock) so that it gets the same interpolated inputs as offline `octoslam run`
    # even when the machine is loaded and those callbacks run late.
    local params=("_config_file:=$config" "_stats_file:=$d/stats.txt" "_map_pub_period:=1.0"
        "_sensor_timeout:=1.0" "_pending_timeout:=2.0" "${extra[@]}")
    if [ "$kind" = nodelet ]; then
        spawn "$name-manager" /usr/lib/nodelet/nodelet manager __name:=octoslam_manager
        spawn "$name-loader" /usr/lib/nodelet/nodelet load octoslam_ros/OctoSlamNodelet \
            /octoslam_manager __name:=octoslam "${params[@]}"
        slam="$name-manager"
    else
        spawn "$name-node" "$node_bin" __name:=octoslam "${params[@]}"
        slam="$name-node"
    fi
    $py "$pkg/test/rostool.py" wait_service /octoslam/save_map 60 ||
        { cat "$work/logs/$slam.log"; fail "$name: octoslam did not start"; }
    spawn "$name-listener" $py "$pkg/test/rostool.py" listen /pose "$d/poses.tum"
    local counted=()
    case "$name" in flight-*) counted=(slam_out_pose poseupdate) ;; esac
    for t in "${counted[@]}"; do
        spawn "$name-count-$t" $py "$pkg/test/rostool.py" count "/$t" "$d/$t.count"
    done
    for f in poses.tum "${counted[@]/%/.count}"; do
        for _ in $(seq 600); do [ -f "$d/$f.ready" ] && break; sleep 0.1; done
        [ -f "$d/$f.ready" ] || fail "$name: the listener for $f did not connect"
    done
    local cpu0
    cpu0="$(cpu_ticks "${pid_of[$slam]}")"
    spawn "$name-play" rosbag play -r "$rate" -d 1 --wait-for-subscribers "$bag" \
        --topics /scan /imu /altitude /tf_static
    wait "${pid_of[$name-play]}" || fail "$name: rosbag play failed"
    unset "pid_of[$name-play]"
    drain_poses "$d/poses.tum"
    echo "$(( $(cpu_ticks "${pid_of[$slam]}") - cpu0 )) $(getconf CLK_TCK)" >"$d/cpu_ticks"
    case "$name" in
        flight-*) probe_map "$name" ;; sdf-*) probe_sdf "$name" ;; loc-*) probe_load "$name" ;;
    esac
    stop "$name-listener"
    for t in "${counted[@]}"; do stop "$name-count-$t"; done
    if [ "$kind" = nodelet ]; then stop "$name-loader"; fi
    stop "$slam"
    cp "$work/logs/$slam.log" "$d/slam.log"
    [ "$kind" != nodelet ] || cat "$work/logs/$name-loader.log" >>"$d/slam.log"
}

# drain_poses FILE — waits until no pose has arrived for 2 s (at most 120 s): the last scans
# are processed and their poses recorded, however loaded the machine is.
drain_poses() {
    local n=-1 m
    for _ in $(seq 60); do
        sleep 2
        m="$(wc -l <"$1")"
        [ "$m" = "$n" ] && return 0
        n="$m"
    done
}

# check_octomap_md5 DIR — the generated octomap_msgs headers carry upstream's MD5 sums (the
# wire types of octomap_server and its clients).
check_octomap_md5() {
    local name sum got
    while read -r name sum; do
        got="$(grep -o 'return "[0-9a-f]\{32\}"' "$1/$name.h" | head -1 | cut -d'"' -f2)"
        [ "$got" = "$sum" ] || fail "octomap_msgs/$name: MD5 $got, upstream $sum ($1)"
    done <<'SUMS'
Octomap 9a45536b45c5e409cd49f04bb2d9999f
OctomapWithPose 20b380aca6a508a657e95526cddaf618
GetOctomap be9d2869d24fe40d6bc21ac21f6bb2c5
BoundingBoxQuery 93aa3d73b866f04880927745f4aab303
SUMS
    echo "octomap_msgs MD5 sums as upstream's: $1"
}

# build_octomap_check INCLUDE_DIR OUT — the liboctomap reader of the octomap_msgs interface.
build_octomap_check() {
    g++ -std=c++14 -O1 -o "$2" "$pkg/test/octomap_check.cpp" -I"$1" \
        $(pkg-config --cflags --libs octomap) -lroscpp -lrosconsole -lroscpp_serialization \
        -lrostime >"$work/octomap_check.log" 2>&1 ||
        { cat "$work/octomap_check.log"; fail "octomap_check does not build"; }
}

# While the SLAM still runs: the octomap_msgs interface, the map topics, save_map (.bt and
# .ot), hector_mapping's interface (ends with a syscommand reset), the reset service.
probe_map() {
    local d="$work/runs/$1"
    "$work/octomap_check" /octoslam "$d" >"$d/octomap.txt" 2>&1 ||
        { cat "$d/octomap.txt"; fail "$1: octomap_msgs interface"; }
    grep "nodes:" "$d/octomap.txt"
    $py "$pkg/test/rostool.py" has_topic /octomap_point_cloud_centers 15 >"$d/cloud.txt" ||
        fail "$1: no point cloud"
    $py "$pkg/test/rostool.py" has_topic /map 15 >"$d/grid.txt" || fail "$1: no occupancy grid"
    $py "$pkg/test/rostool.py" save_map /octoslam/save_map "$d/map.bt" >"$d/save.txt" ||
        fail "$1: save_map .bt: $(cat "$d/save.txt")"
    $py "$pkg/test/rostool.py" save_map /octoslam/save_map "$d/map.ot" >>"$d/save.txt" ||
        fail "$1: save_map .ot"
    if $py "$pkg/test/rostool.py" save_map /octoslam/save_map "$d/no/such/dir/map.bt" \
        >>"$d/save.txt"; then fail "$1: save_map into a missing directory succeeded"; fi
    $py "$pkg/test/rostool.py" hector_probe >"$d/hector.txt" 2>&1 ||
        { cat "$d/hector.txt"; fail "$1: hector_mapping interface"; }
    $py "$pkg/test/rostool.py" reset /octoslam/reset >"$d/reset.txt" || fail "$1: reset"
}

# While a localizing SLAM (`map_file`, `mapping: off`) still runs: load_map refuses a missing
# file and a map of another resolution, and loads the prior map again (the next scan searches
# around the current pose; docs/design.md §19).
probe_load() {
    local d="$work/runs/$1"
    if $py "$pkg/test/rostool.py" load_map /octoslam/load_map "$d/no/such.bt" >"$d/load.txt"; then
        fail "$1: load_map of a missing file succeeded"
    fi
    if $py "$pkg/test/rostool.py" load_map /octoslam/load_map "$prior_coarse" >>"$d/load.txt"; then
        fail "$1: load_map of a 0.1 m map succeeded"
    fi
    $py "$pkg/test/rostool.py" load_map /octoslam/load_map "$prior_map" >>"$d/load.txt" ||
        fail "$1: load_map $prior_map: $(cat "$d/load.txt")"
    cat "$d/load.txt"
}

# check_localized NAME BAG OFFLINE.tum BOUND — poses as many as offline, the position RMSE
# within BOUND (m), nothing mapped.
check_localized() {
    local d="$work/runs/$1" online offline n_on n_off
    read -r _ online n_on < <($py "$pkg/test/bagtool.py" rmse "$2" "$d/poses.tum")
    read -r _ offline n_off < <($py "$pkg/test/bagtool.py" rmse "$2" "$3")
    echo "$1: localization RMSE online $online m ($n_on poses), offline $offline m ($n_off poses)"
    [ "$n_on" -ge $((n_off * 95 / 100)) ] || fail "$1: only $n_on poses (offline $n_off)"
    awk -v a="$online" -v b="$4" 'BEGIN { exit !(a <= b) }' ||
        fail "$1: online RMSE $online m over the bound $4 m"
    awk '$1 == "mapped" && $2 != 0 { exit 1 }' "$d/stats.txt" ||
        fail "$1: scans were mapped with mapping off: $(cat "$d/stats.txt")"
    report_stats "$1"
}

# While a `map_kind: sdf` SLAM still runs: the zero-crossing cloud, with points.
probe_sdf() {
    local d="$work/runs/$1" n
    $py "$pkg/test/rostool.py" has_topic /sdf_surface 15 >"$d/sdf.txt" ||
        fail "$1: no sdf_surface cloud"
    cat "$d/sdf.txt"
    n="$(awk '/ points$/ {print $2}' "$d/sdf.txt")"
    [ "${n:-0}" -gt 100 ] || fail "$1: sdf_surface has ${n:-0} points"
}

# check_run NAME BAG OFFLINE.tum — RMSE online vs offline.
check_run() {
    local d="$work/runs/$1" online offline n_on n_off
    read -r _ online n_on < <($py "$pkg/test/bagtool.py" rmse "$2" "$d/poses.tum")
    read -r _ offline n_off < <($py "$pkg/test/bagtool.py" rmse "$2" "$3")
    echo "$1: position RMSE online $online m ($n_on poses), offline $offline m ($n_off poses)"
    [ "$n_on" -ge $((n_off * 95 / 100)) ] || fail "$1: only $n_on poses (offline $n_off)"
    awk -v a="$online" -v b="$offline" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d <= 0.1 * b) }' ||
        fail "$1: online RMSE $online m not within 10 % of offline $offline m"
    report_stats "$1"
}

check_map() {
    local d="$work/runs/$1"
    cat "$d/cloud.txt" "$d/grid.txt" "$d/save.txt" "$d/reset.txt"
    [ -s "$d/map.bt" ] && [ -s "$d/map.ot" ] || fail "$1: no map file"
    convert_octree "$d/map.bt" "$d/converted.ot" >"$d/convert.txt" 2>&1 ||
        { cat "$d/convert.txt"; fail "$1: convert_octree could not read map.bt"; }
    [ -s "$d/converted.ot" ] || fail "$1: convert_octree wrote nothing"
    echo "$1: convert_octree read map.bt ($(stat -c %s "$d/map.bt") bytes) and wrote converted.ot"
}

# check_hector NAME — hector_mapping's outputs: one slam_out_pose and one poseupdate per pose;
# the initialpose and syscommand of hector_probe reached the SLAM.
check_hector() {
    local d="$work/runs/$1" poses t n
    poses="$(wc -l <"$d/poses.tum")"
    for t in slam_out_pose poseupdate; do
        n="$(cat "$d/$t.count")"
        [ "$n" = "$poses" ] || fail "$1: $n messages on /$t, $poses on /pose"
    done
    cat "$d/hector.txt"
    grep -q "matched from (0.500 m, -0.250 m, 0.300 rad)" "$d/slam.log" ||
        fail "$1: /initialpose did not set the pose"
    grep -q 'syscommand "reset"' "$d/slam.log" || fail "$1: /syscommand reset ignored"
    echo "$1: $poses poses on /pose, /slam_out_pose and /poseupdate; initialpose and syscommand handled"
}

report_stats() {
    local d="$work/runs/$1" ticks hz scans
    read -r ticks hz <"$d/cpu_ticks"
    scans="$(awk '$1 == "processed" {print $2}' "$d/stats.txt")"
    echo "$1: $(tr '\n' ' ' <"$d/stats.txt")"
    awk -v t="$ticks" -v hz="$hz" -v n="$scans" -v name="$1" 'BEGIN {
        if (n > 0) printf "%s: process CPU %.2f ms per scan (all threads, %d scans)\n", name, 1e3 * t / hz / n, n }'
}

# check_hostile NAME BAG — warnings for each fault, poses after all of them.
check_hostile() {
    local d="$work/runs/$1" log after total
    log="$d/slam.log"
    grep -q "out of order" "$log" || fail "$1: no warning for the out-of-order scan"
    grep -q "no IMU reading" "$log" || fail "$1: no warning for the missing IMU stretch"
    grep -q "jumped forward" "$log" || fail "$1: no warning for the stamp jump"
    grep -Eq "no usable beams|skipped" "$log" || fail "$1: no warning for the empty scans"
    # Poses stamped after the last fault (header stamps ≥ t0 + 20 s, i.e. + 5 s of jump).
    read -r after total < <($py - "$2" "$d/poses.tum" <<'EOF'
import sys, rosbag
with rosbag.Bag(sys.argv[1]) as b:
    stamps = [m.header.stamp.to_sec() for _, m, _ in b.read_messages(topics=["/scan"])]
t0 = stamps[0]
poses = [float(l.split()[0]) for l in open(sys.argv[2]) if l.strip()]
late_scans = sum(1 for s in stamps if s >= t0 + 20.0)
print(sum(1 for p in poses if p >= t0 + 20.0), late_scans)
EOF
)
    echo "$1: $(grep -c WARN "$log") warnings; $after poses for the $total scans after the faults"
    [ "$after" -ge $((total * 9 / 10)) ] || fail "$1: it stopped publishing poses after the faults"
    report_stats "$1"
}

# check_realtime NAME BAG OFFLINE.tum assert|report — scans in vs poses out.
check_realtime() {
    local d="$work/runs/$1" scans poses offline received gaps
    scans="$($py "$pkg/test/bagtool.py" count "$2" /scan)"
    poses="$(wc -l <"$d/poses.tum")"
    offline="$(wc -l <"$3")"
    received="$(awk '$1 == "received" {print $2}' "$d/stats.txt")"
    gaps="$(awk '$1 == "seq_gaps" {print $2}' "$d/stats.txt")"
    echo "$1: $scans scans in the bag, $received received ($gaps lost before the callback), $poses poses out (offline: $offline)"
    report_stats "$1"
    [ "$4" = assert ] || return 0
    [ "$received" = "$scans" ] && [ "$gaps" = 0 ] || fail "$1: scans dropped at 1x"
    [ "$poses" = "$offline" ] || fail "$1: $poses poses, offline $offline"
}

check_nothing_left() {
    local p left=0
    for p in "${pids[@]}"; do
        if kill -0 "$p" 2>/dev/null; then echo "still running: $p $(tr '\0' ' ' <"/proc/$p/cmdline")"; left=1; fi
    done
    if pgrep -f "$work" >/dev/null; then pgrep -af "$work"; left=1; fi
    [ "$left" = 0 ] || fail "processes left behind"
    echo "no process left behind"
}
