# gaingen — from a mission file to verified gains and generated constexpr tables (host only).
# mission: files and plant models; control: ZOH, structure, Riccati; placement: robust pole placement;
# analysis: modes, margins and responses of the loops; design: the pipeline, fixed point and emission
# (srpctl::gaingen); cli: the gaingen executable.
add_subdirectory(mission)
add_subdirectory(control)
add_subdirectory(placement)
add_subdirectory(analysis)
add_subdirectory(design)
add_subdirectory(cli)
