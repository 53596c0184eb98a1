# The wire schema (protobuf) arrives with the networked server (issue 3).
