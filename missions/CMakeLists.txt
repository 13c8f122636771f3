# The shipped missions: the one list (srpctl_add_mission, cmake/SrpctlMission.cmake). Each gives its
# generated tables, C entry point, replay and HIL peer programs, and processor-in-the-loop tests.
# PIL: hostsim flies the mission's own design for PIL_STEPS samples, with and without PIL_FAULTS (steps k;
# @i: component i only), and each target replays the golden traces; the statuses required prove the traces
# reach the paths they are meant to. Lengths: enough for the transient and the steady state, few enough for QEMU.
srpctl_add_mission(NAME paper MISSION paper.toml
  PIL_STEPS 300  # 30 s at 0.1 s: settles in 7.7 s
  PIL_FAULTS "40:nan@0,41:nan@1,50:inf@0,51:-inf@1,60-74:drop,90:set=1e12@0,91:set=-1e300@1,110:offset=300,130:set=4.9e-324@0,131:set=-0@1"
  PIL_FAULTS_REQUIRE rejection=1 rejection=2 rejection=3 degraded)
srpctl_add_mission(NAME leo_cubesat MISSION leo-cubesat.toml
  PIL_STEPS 400  # 400 s at 1 s: the saturated transient and the noise-driven steady state
  PIL_FAULTS "100:nan@2,120:inf@0,121:-inf@1,150-162:drop,200:set=1e12@0,230:offset=70@1,260:set=4.9e-324@2"
  PIL_REQUIRE saturated norm_limited
  PIL_FAULTS_REQUIRE rejection=1 rejection=2 rejection=3 rejection=4 degraded saturated)
srpctl_add_mission(NAME leo_orbit_raise MISSION leo-orbit-raise.toml
  PIL_STEPS 300  # 300 s at 1 s: the transient against the full force model's residual
  PIL_FAULTS "60:nan@1,80:inf@2,81:-inf@0,120-131:drop,180:set=1e12@1,220:offset=70@0"
  PIL_FAULTS_REQUIRE rejection=1 rejection=2 rejection=3 rejection=4 degraded)
srpctl_add_mission(NAME explicit_example MISSION explicit-example.toml
  PIL_STEPS 300  # 15 s at 0.05 s
  PIL_FAULTS "40:nan,60:inf,61:-inf,80-95:drop,120:set=100,140:offset=1.5,160:set=-0"
  PIL_FAULTS_REQUIRE rejection=1 rejection=2 rejection=3 degraded)

# A user's missions, with no edit here: -DSRPCTL_EXTRA_MISSIONS="NAME=path/to/mission.toml;..." declares each as
# the shipped ones are, in every preset: its tables, C entry point, programs, PIL over the whole horizon (with a
# NaN, an infinity and a dropout burst at its start), its loop digest and HIL tests.
set(SRPCTL_EXTRA_MISSIONS "" CACHE STRING "NAME=mission.toml entries declared like the shipped missions")
foreach(entry IN LISTS SRPCTL_EXTRA_MISSIONS)
  if(NOT entry MATCHES "^([A-Za-z_][A-Za-z0-9_]*)=(.+)$")
    message(FATAL_ERROR "SRPCTL_EXTRA_MISSIONS: \"${entry}\": expected NAME=path/to/mission.toml, NAME a C identifier")
  endif()
  set(name "${CMAKE_MATCH_1}")
  get_filename_component(file "${CMAKE_MATCH_2}" ABSOLUTE BASE_DIR "${CMAKE_SOURCE_DIR}")  # relative: to the source tree
  srpctl_add_mission(NAME ${name} MISSION "${file}"
    PIL_STEPS ALL PIL_FAULTS "3:nan,5:inf,8-9:drop" PIL_FAULTS_REQUIRE rejection=1 rejection=2)
endforeach()
