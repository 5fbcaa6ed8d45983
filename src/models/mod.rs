pub mod gear_stage;
