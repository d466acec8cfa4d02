//! The crank-angle cylinder model (MODEL.md eqs. 19-28, 34-42), one instance per cylinder.
