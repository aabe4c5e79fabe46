# simulate_campaign_dives(OUT SEED_PREFIX DIR_PREFIX [simulate options...]): three nemosens
# dives of one plan on 1, 2 and 3 May 2024 at 09:00 UTC (each one's tie lines cross the
# others' lines), dive k simulated with seed <SEED_PREFIX>k into OUT/<DIR_PREFIX>k. Sets
# `dives` to the entries of campaign.json's "dives" array: D01 and D02 calibrated on their own
# simulated FoM, D03 on D01's (from_dive). Needs run() (run_command.cmake) and AUVMAG.
function(simulate_campaign_dives out seed_prefix dir_prefix)
  set(entries "")
  foreach(k 1 2 3)
    set(dir ${dir_prefix}${k})
    run(0 ${AUVMAG} -q simulate --preset nemosens --seed ${seed_prefix}${k} ${ARGN}
        --start 2024-05-0${k}T09:00:00Z --out ${out}/${dir})
    file(READ "${out}/${dir}/truth.json" truth)
    string(JSON start GET "${truth}" foms 0 start)
    string(JSON end GET "${truth}" foms 0 end)
    set(calibration "{\"foms\": [\"${start}/${end}\"]}")
    if(k EQUAL 3)
      set(calibration "{\"from_dive\": \"D01\"}")
    endif()
    if(k GREATER 1)
      string(APPEND entries ",\n    ")
    endif()
    string(APPEND entries
           "{\"name\": \"D0${k}\", \"logs\": [\"${dir}/log.csv\"], \"calibration\": ${calibration}}")
  endforeach()
  set(dives "${entries}" PARENT_SCOPE)
endfunction()
