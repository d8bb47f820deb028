# Tests that cross components or need the wmake-built OpenFOAM side. Unit tests of a
# component live beside its code.

# The tutorials' post-processing calls and plots, on constructed results (no coupled run).
if(TARGET bfbBubbles)
  bfb_add_test(NAME tutorial_postprocessing_defaults LABEL unit
    COMMAND ${BFB_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tutorials/postProcessingDefaults.py $<TARGET_FILE:bfbBubbles>)
endif()

# Every tutorial works from a copy anywhere: no links, no paths through '..' (seconds)
bfb_add_test(NAME tutorial_copyable LABEL unit
  COMMAND ${BFB_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tutorials/copyable.py)
# Time averages with autocorrelation-aware confidence intervals and the MSER-5 window start
# (tutorials/bfbTimeAverage.py); the intervals' coverage on AR(1) series.
bfb_add_test(NAME tutorial_time_average LABEL unit
  COMMAND ${BFB_PYTHON} ${PROJECT_SOURCE_DIR}/tutorials/tests/timeAverage.py)
# The study's per-case series and statistics on a constructed case (bfbStudyStats.py)
bfb_add_test(NAME tutorial_study_stats LABEL unit
  COMMAND ${BFB_PYTHON} ${PROJECT_SOURCE_DIR}/tutorials/tests/studyStats.py)
# A setting's error against a reference, statistic by statistic, with its verdict (bfbStudyCompare.py)
bfb_add_test(NAME tutorial_study_compare LABEL unit
  COMMAND ${BFB_PYTHON} ${PROJECT_SOURCE_DIR}/tutorials/tests/studyCompare.py)
bfb_add_test(NAME tutorial_time_average_coverage LABEL unit
  COMMAND ${BFB_PYTHON} ${PROJECT_SOURCE_DIR}/tutorials/tests/timeAverageCoverage.py)

# The constant-property gases of the cases and the tests' gas constants come from
# bfbChem transport, none is typed by hand (a scan of the sources).
bfb_add_test(NAME gas_properties_generated LABEL unit
  COMMAND ${BFB_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tutorials/gasPropertiesGenerated.py)

if(BFB_BUILD_FOAM_TESTS)
  # Runs Debian's OpenFOAM applications in the project's environment (etc/bashrc).
  set(BFB_FOAM_ENV ". ${PROJECT_SOURCE_DIR}/etc/bashrc &&")
  bfb_add_test(NAME foam_bedStatistics_postProcess LABEL integration
    COMMAND bash -c "${BFB_FOAM_ENV} exec ${BFB_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/foam/bedStatisticsCase.py")
endif()

if(BFB_BUILD_FOAM_TESTS)
  # Verification cases of the coupled solver (tutorials/verification/).
  bfb_add_test(NAME coupled_single_particle_settling LABEL integration
    COMMAND bash -c "${BFB_FOAM_ENV} exec ${BFB_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/verification/singleParticleSettling.py")
endif()
if(BFB_BUILD_FOAM_TESTS)
  bfb_add_test(NAME coupled_packed_bed_ergun LABEL integration TIMEOUT 1200
    COMMAND bash -c "${BFB_FOAM_ENV} exec ${BFB_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/verification/packedBed.py")
endif()
if(BFB_BUILD_FOAM_TESTS)
  bfb_add_test(NAME coupled_stiff_drag LABEL integration
    COMMAND bash -c "${BFB_FOAM_ENV} exec ${BFB_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/verification/singleParticleSettling.py --stiff")
endif()
if(BFB_BUILD_FOAM_TESTS)
  # About 7 minutes: not in the default set (see the status in the script).
  bfb_add_test(NAME coupled_fixed_bed_pfr LABEL integration
    COMMAND bash -c "${BFB_FOAM_ENV} exec ${BFB_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/verification/fixedBedPfr.py")
  bfb_add_test(NAME coupled_fluidized_restart LABEL integration TIMEOUT 900
    COMMAND bash -c "${BFB_FOAM_ENV} exec ${BFB_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/verification/fluidizedRestart.py")
  # Bad input to the solver: named errors within seconds, never a hang or a lost message
  bfb_add_test(NAME coupled_bad_input LABEL integration
    COMMAND bash -c "${BFB_FOAM_ENV} exec ${BFB_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/robustness/solverBadInput.py")
  # Write times marked complete last; restarts from the latest complete one (2 ranks, s);
  # the same under random SIGKILLs of the coldBFB tutorial (long, ~10 minutes)
  bfb_add_test(NAME coupled_restart_latest_complete LABEL integration
    COMMAND bash -c "${BFB_FOAM_ENV} exec ${BFB_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/robustness/restartLatestComplete.py corrupt")
  bfb_add_test(NAME coupled_kill_restart LABEL long TIMEOUT 3600
    COMMAND bash -c "${BFB_FOAM_ENV} exec ${BFB_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/robustness/restartLatestComplete.py kill")
  bfb_add_test(NAME coupled_voidage_constructed LABEL integration
    COMMAND bash -c "${BFB_FOAM_ENV} exec ${BFB_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/verification/voidage.py")
  bfb_add_test(NAME coupled_thermal_relaxation LABEL integration
    COMMAND bash -c "${BFB_FOAM_ENV} exec ${BFB_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/verification/thermalRelaxation.py")
  # The front/back wall sink (fvOption frontBackWallHeat) on a gas at rest, about 15 s
  bfb_add_test(NAME coupled_front_back_walls LABEL integration
    COMMAND bash -c "${BFB_FOAM_ENV} exec ${BFB_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/verification/frontBackWalls.py")
  bfb_add_test(NAME coupled_methanation_energy_balance LABEL integration TIMEOUT 900
    COMMAND bash -c "${BFB_FOAM_ENV} exec ${BFB_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/verification/methanationEnergyBalance.py")
  bfb_add_test(NAME coupled_fluidization_curve LABEL integration TIMEOUT 1200
    COMMAND bash -c "${BFB_FOAM_ENV} exec ${BFB_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/verification/fluidizationCurve.py")
endif()
if(BFB_BUILD_FOAM_TESTS)
  # Thermochemistry verification 1: adiabatic closed box with a resting catalyst bed
  # (tutorials/verification/adiabaticBox), about 10 s.
  bfb_add_test(NAME coupled_adiabatic_box LABEL integration
    COMMAND bash -c "${BFB_FOAM_ENV} exec ${BFB_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/verification/adiabaticBox.py")
  # Thermochemistry verification 5: stiff and extreme variants of tutorials/methanationBFB
  # (Ar-filled start, 900 K, 10 bar, catalyst x100, dt x10), 2-3 minutes.
  bfb_add_test(NAME coupled_stiff_extremes LABEL integration
    COMMAND bash -c "${BFB_FOAM_ENV} exec ${BFB_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/verification/stiffExtremes.py")
endif()
if(BFB_BUILD_FOAM_TESTS)
  # tutorials/methanationBFB: Table 3's cases 2-7 (-case N) and per-case heat modes off
  # (convection only with Gunn; no convection), short 2-rank runs, 3-5 minutes.
  bfb_add_test(NAME tutorial_methanation_cases LABEL integration TIMEOUT 1800
    COMMAND bash -c "${BFB_FOAM_ENV} exec ${BFB_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tutorials/methanationCases.py")
  # The parametric study's driver (Allrun-study): named errors, two short cases sharing a
  # bed, study.json's schema, no rerun of finished cases, a kill and its resume (~2.5 min)
  bfb_add_test(NAME tutorial_study_driver LABEL integration TIMEOUT 1200
    COMMAND bash -c "${BFB_FOAM_ENV} exec ${BFB_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tutorials/studyDriver.py")
  bfb_add_test(NAME tutorial_coldBFB_bubbles LABEL integration TIMEOUT 900
    COMMAND bash -c "${BFB_FOAM_ENV} exec ${BFB_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tutorials/coldBubbles.py")
  # The tutorials' contact switch (hooke/stiffness -> gran/lsd) within the beds' spread: settled
  # beds of three seeds per style (about 7 minutes) and the fluidized quick coldBFB (about 6)
  foreach(check settled soft fluidized)
    bfb_add_test(NAME tutorial_contact_switch_${check} LABEL long TIMEOUT 3600
      COMMAND bash -c "${BFB_FOAM_ENV} exec ${BFB_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tutorials/contactSwitch.py ${check} --workdir ${CMAKE_CURRENT_BINARY_DIR}/work_contact_switch_${check}")
  endforeach()
  # The quick tutorial's thermal steady state at T0 = 623, 673, 723 K, 0.8 s each on 2 ranks
  # (about 40 minutes of 2 cores): long, not in the default labels
  bfb_add_test(NAME tutorial_methanation_steady_state LABEL long TIMEOUT 10800
    COMMAND bash -c "${BFB_FOAM_ENV} exec ${BFB_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tutorials/methanationSteadyState.py")
endif()
if(BFB_BUILD_FOAM_TESTS AND TARGET bfbWriteParticlesH5Test)
  # particles.h5 from the real writer in a case's time folders: OpenFOAM's utilities
  # (foamListTimes, foamToVTK, decomposePar, reconstructPar) work and leave it intact;
  # bfbBubbles reads it.
  set(BFB_PH5_ARGS $<TARGET_FILE:bfbWriteParticlesH5Test>)
  if(TARGET bfbBubbles)
    list(APPEND BFB_PH5_ARGS $<TARGET_FILE:bfbBubbles>)
  endif()
  string(REPLACE ";" " " BFB_PH5_ARGS "${BFB_PH5_ARGS}")
  bfb_add_test(NAME foam_particles_h5_utilities LABEL integration
    COMMAND bash -c "${BFB_FOAM_ENV} exec ${BFB_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/foam/particlesH5Case.py ${BFB_PH5_ARGS}")
endif()
if(BFB_BUILD_FOAM_TESTS AND TARGET bfbWriteParticlesH5Test AND TARGET bfbParticlesXdmf)
  # <case>/particles.xdmf read back by ParaView's XDMF Reader (pvbatch) equals particles.h5,
  # beside the gas from ParaView's OpenFOAM reader; also after decomposePar/reconstructPar
  bfb_add_test(NAME foam_particles_xdmf LABEL integration
    COMMAND bash -c "${BFB_FOAM_ENV} exec ${BFB_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/foam/particlesXdmf.py $<TARGET_FILE:bfbWriteParticlesH5Test> $<TARGET_FILE:bfbParticlesXdmf>")
endif()
