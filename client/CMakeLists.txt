# Clients: shared connection code, helm (trainee), instructor CLI.
# Visual channel and debrief clients arrive with later issues.

# Connection to coxswain-server ("common/connection.h").
coxswain_module(coxswain_client_common common coxswain_protocol Boost::system Threads::Threads)
