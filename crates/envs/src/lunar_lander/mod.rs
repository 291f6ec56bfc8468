//! LunarLander (being written).
