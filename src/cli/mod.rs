//! The radcol command line.
