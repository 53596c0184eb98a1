# Physics on Simbody, motion cueing, and (later) the real-time loop and sessions.
coxswain_module(coxswain_physics physics coxswain_sea coxswain_boat SimTKsimbody)
coxswain_module(coxswain_motion motion coxswain_math)
add_subdirectory(tools)
