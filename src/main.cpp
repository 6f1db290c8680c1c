#include "cli/app.hpp"

int main(int argc, char** argv) { return granlab::cli::run_app(argc, argv); }
