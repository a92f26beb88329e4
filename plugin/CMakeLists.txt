add_library(hsm
  src/model/Diagnostics.cpp
  src/model/Spec.cpp
  src/model/Schema.cpp
  src/model/XmlReader.cpp
  src/model/Validator.cpp
  src/model/Builder.cpp
  src/model/AttachedMass.cpp
  src/model/XmlWriter.cpp
  src/legacy/LegacyReader.cpp
  src/elements/BodyKinematicsCache.cpp
  src/elements/CubicSpringSet.cpp
  src/elements/HydrodynamicFacetSet.cpp
  src/elements/DiscBeamSet.cpp
  src/environment/ForcingFunction.cpp
  src/elements/MuscleSet.cpp
  src/elements/HillMuscleCurves.cpp
  src/environment/PlaneContactSet.cpp
  src/environment/PrescribedFrame.cpp
  src/environment/NodeLoadSet.cpp
  src/output/Units.cpp
  src/output/NumberFormat.cpp
  src/output/LoadCell.cpp
  src/output/ContinuousAngles.cpp
  src/output/Recorder.cpp
  src/output/CsvWriter.cpp
  src/output/ResultsRowWriter.cpp
  src/output/SceneRecorder.cpp
  src/output/RunDescription.cpp
  src/output/Base64.cpp
  src/output/SeriesDecimation.cpp
  src/output/HtmlReport.cpp
  src/sim/Simulation.cpp
  src/sim/MersonStepper.cpp
  src/sim/SimbodyInverse6.cpp
  src/sim/LimitMonitor.cpp
  src/sim/Log.cpp
  src/sim/StateFile.cpp
  src/sim/ModelSnapshot.cpp
  src/sim/StaticEquilibrium.cpp
  src/sim/SegmentTest.cpp
  src/output/SegmentCurveCsv.cpp
  src/analysis/CurveRating.cpp
  src/analysis/CsvTable.cpp
  src/analysis/CfcFilter.cpp
  src/analysis/HeadInjuryCriterion.cpp
  src/analysis/NeckInjuryCriterion.cpp
  src/analysis/Nij.cpp
  src/analysis/DynamicResponseIndex.cpp
  src/analysis/CriteriaSummary.cpp
  src/sweep/NormalQuantile.cpp
  src/sweep/SweepDesign.cpp
  src/sweep/SweepReader.cpp
  src/sweep/SweepSummary.cpp
  src/sweep/SweepReport.cpp
  src/sweep/Sensitivity.cpp
)
add_library(hsm::hsm ALIAS hsm)
target_include_directories(hsm PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(hsm PUBLIC SimTKsimbody SimTKmath SimTKcommon PRIVATE tinyxml2::tinyxml2 Eigen3::Eigen nlohmann_json::nlohmann_json)
# Consumers include Simbody headers through ours: they must not see NDEBUG either.
target_compile_options(hsm PUBLIC -UNDEBUG)
target_compile_options(hsm PRIVATE -Wall -Wextra)
set_target_properties(hsm PROPERTIES POSITION_INDEPENDENT_CODE ON)
if(HSM_FAST_SIMBODY_INVERSE)
  set_source_files_properties(src/sim/SimbodyInverse6.cpp PROPERTIES COMPILE_DEFINITIONS HSM_FAST_SIMBODY_INVERSE)
endif()
set_source_files_properties(src/output/HtmlReport.cpp PROPERTIES
  COMPILE_DEFINITIONS "HSM_REPORT_TEMPLATE_BUILD_PATH=\"${HSM_REPORT_TEMPLATE}\"")

add_executable(hsm_cli cli/hsm.cpp cli/HeapPages.cpp cli/Progress.cpp cli/CriteriaCommand.cpp cli/ImportCommand.cpp cli/ReportCommand.cpp
  cli/LiveView.cpp cli/RunFolder.cpp cli/SweepCommand.cpp)
target_link_libraries(hsm_cli PRIVATE hsm CLI11::CLI11)
target_compile_options(hsm_cli PRIVATE -Wall -Wextra)
set_target_properties(hsm_cli PROPERTIES OUTPUT_NAME hsm)
