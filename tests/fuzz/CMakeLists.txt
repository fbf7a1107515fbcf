# libFuzzer targets of the config and data readers, built by the "fuzz" preset with
# clang: fuzz_<target> over tests/fuzz/<target>/ (the seed corpus). ctest replays each corpus
# once without fuzzing; `tools/run fuzz <target> <seconds>` fuzzes one target for a bounded time.
set(SPANBENCH_FUZZ_TARGETS config pcd tum imu map merge mcap)
# fuzz_bag: the bag messages' own decoding, when the ROS message headers are there (tools/run
# installs them).
if(TARGET spanbench_rosbag_messages)
  list(APPEND SPANBENCH_FUZZ_TARGETS bag)
else()
  message(WARNING "no ROS message headers (librosbag-storage-dev, libsensor-msgs-dev, ...): "
                  "no fuzz_bag")
endif()
foreach(t IN LISTS SPANBENCH_FUZZ_TARGETS)
  add_executable(fuzz_${t} fuzz_${t}.cpp)
  target_link_libraries(fuzz_${t} PRIVATE spanbench_sim spanbench_worlds spanbench_map_io)
  target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  spanbench_configure_target(fuzz_${t})
  # Every corpus file as an argument: libFuzzer runs each once and fails on any finding.
  add_test(NAME fuzz_replay_${t}
           COMMAND sh -c "exec \"$0\" \"$1\"/*" $<TARGET_FILE:fuzz_${t}>
                   ${CMAKE_CURRENT_SOURCE_DIR}/${t})
endforeach()
target_link_libraries(fuzz_merge PRIVATE spanbench_shard_inputs)
target_link_libraries(fuzz_mcap PRIVATE spanbench_mcap)
if(TARGET fuzz_bag)
  target_link_libraries(fuzz_bag PRIVATE spanbench_rosbag_messages)
endif()
