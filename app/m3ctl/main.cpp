// m3ctl — scriptable access to the M3 feed-support models: JSON on stdout, errors on stderr.
#include "app/m3ctl/Command.hpp"

int main(int argc, char** argv) {
    return m3::cli::run(argc, argv);
}
