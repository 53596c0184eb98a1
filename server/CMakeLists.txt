# Physics on Simbody, motion cueing, and (later) the real-time loop and sessions.
coxswain_module(coxswain_physics physics coxswain_sea coxswain_boat SimTKsimbody)
# Simbody 3.7's headers predate C++20's rewritten comparisons (ambiguous
# operator== on its index types), so the files that include them build as C++17.
set_target_properties(coxswain_physics PROPERTIES CXX_STANDARD 17)
coxswain_module(coxswain_motion motion coxswain_math nlohmann_json::nlohmann_json)
# UDP datagrams to a motion-platform controller (sockets live apart from the pure motion code).
coxswain_module(coxswain_motion_udp motion_udp coxswain_motion Boost::system Threads::Threads)

# --- networked server (issue 3) below this line ---
add_subdirectory(tools)
# Sessions, hub and listener: sockets only, no physics ("net/session.h").
coxswain_module(coxswain_net net coxswain_protocol Boost::system Threads::Threads spdlog::spdlog)
