//! The FMI 2.0 co-simulation shell around [`crate::Engine`].
