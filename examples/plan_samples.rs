//! Prints the planner core's references for the paper robot's default plan at the times given on
//! the command line, one JSON object per line: the independent reference the Python tests
//! compare PolynomialPlanner.fmu against.

use spacerobot_fmu::models::description::load;
use spacerobot_fmu::models::polynomial_planner::default_spec;
use spacerobot_fmu::planner;
use spacerobot_fmu::robot::description::shipped;

fn main() {
    let desc = load(&shipped("paper.toml")).expect("the paper robot loads");
    let spec = default_spec(&desc).expect("the paper robot has a planner");
    let plan = planner::plan(&desc.robot, &spec).expect("the default plan is feasible");
    for arg in std::env::args().skip(1) {
        let t: f64 = arg.parse().expect("a time in seconds");
        let s = plan.sample(t);
        let mut fields = vec![
            format!("\"t\": {t:?}"),
            format!("\"base.theta_plan\": {:?}", s.base_theta_plan),
        ];
        for (arm, a) in desc.robot.arms.iter().zip(&s.arms) {
            let n = &arm.name;
            for j in 0..2 {
                let i = j + 1;
                fields.push(format!("\"{n}.q_ref[{i}]\": {:?}", a.q_ref[j]));
                fields.push(format!("\"{n}.dq_ref[{i}]\": {:?}", a.dq_ref[j]));
                fields.push(format!("\"{n}.ddq_ref[{i}]\": {:?}", a.ddq_ref[j]));
                fields.push(format!("\"{n}.dddq_ref[{i}]\": {:?}", a.dddq_ref[j]));
                fields.push(format!("\"{n}.ddddq_ref[{i}]\": {:?}", a.ddddq_ref[j]));
                fields.push(format!("\"{n}.theta_ref[{i}]\": {:?}", a.theta_ref[j]));
            }
            fields.push(format!("\"{n}.theta0_share\": {:?}", a.share));
            fields.push(format!("\"{n}.c\": {:?}", a.c));
        }
        println!("{{{}}}", fields.join(", "));
    }
}
