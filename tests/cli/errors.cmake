# SPDX-License-Identifier: MIT
# The error path of every command, one script per class (tests/cli/errors_*.sh, each looping over the
# subcommands), and `gouge show` (tests/cli/show_roundtrip.sh). Seconds each; run under the sanitizers too.
gouge_cli_scripts(errors NAMES out_file out_unwritable full_disk scene_dir messages LABELS cli fast)
gouge_cli_scripts(show NAMES roundtrip LABELS cli fast)
