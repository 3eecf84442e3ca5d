// Replaced by the package reader and writer.
