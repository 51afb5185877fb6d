# The process plumbing every part shares and no file format defines: whole-file
# reads with a size bound, atomic writes and output folders, the removal of
# half-written outputs on a signal, input errors and their message text, and
# the seeded random stream. Uses nothing of mapfkc.
mapfkc_part(base
  src/file_io.cpp
  src/input_error.cpp
  src/message_text.cpp
  src/output_folder.cpp
  src/signal_cleanup.cpp
  src/significant_digits.cpp
)
