//! The paper planner's refusals and log in the FMU's variable names: the messages users and the
//! Python tests read, word for word, and every name they use is a variable of the FMU.

use super::{declarations, refusal_message, summary};
use crate::models::robot_parameters::FmiNames;
use crate::planner::{ArmSpec, Parameter, PlanNames, PlanSpec, PlanningModel, Setting, plan};
use crate::robot::Robot;

fn deg(x: f64) -> f64 {
    x.to_radians()
}

/// The paper's section 4 motion, base 0° → `base_final`, `b4` and split chosen by the planner.
fn paper_spec(model: PlanningModel, base_final: f64) -> PlanSpec {
    let arm = |start: [f64; 2], end: [f64; 2]| ArmSpec {
        theta_start: start.map(deg),
        theta_final: end.map(deg),
        b4: None,
        share: None,
    };
    PlanSpec {
        model,
        t_start: 0.0,
        duration: 10.0,
        base_theta_start: 0.0,
        base_theta_final: base_final,
        arms: vec![
            arm([0.0, 30.0], [30.0, 60.0]),
            arm([180.0, 150.0], [140.0, 100.0]),
        ],
    }
}

fn message(robot: &Robot, spec: &PlanSpec) -> String {
    let refusal = plan(robot, spec).expect_err("must be refused");
    refusal_message(robot, &refusal)
}

/// A renamed variable or a reworded sentence shows here: these are the messages the FMU gave
/// before its planner returned typed refusals.
#[test]
fn refusals_read_as_before_in_the_fmus_names() {
    let robot = crate::robot::tests::paper();
    let ok = paper_spec(PlanningModel::Paper, deg(5.0));
    let refused = |change: &dyn Fn(&mut PlanSpec)| {
        let mut spec = ok.clone();
        change(&mut spec);
        message(&robot, &spec)
    };
    assert_eq!(
        refused(&|s| s.duration = -1.0),
        "T = -1: the motion duration must be finite and > 0"
    );
    assert_eq!(
        refused(&|s| s.t_start = f64::INFINITY),
        "t_start = inf: must be finite"
    );
    assert_eq!(
        refused(&|s| s.arms[1].theta_final[0] = f64::NAN),
        "balance.theta_final[1] = NaN: must be finite"
    );
    assert_eq!(
        refused(&|s| s.arms[0].theta_start[1] = f64::NAN),
        "mission.theta_start[2] = NaN: must be finite"
    );
    assert_eq!(
        refused(&|s| s.arms[0].b4 = Some(f64::NAN)),
        "mission.b4 = NaN: must be finite"
    );
    assert_eq!(
        refused(&|s| s.arms[1].share = Some(f64::NEG_INFINITY)),
        "balance.share = -inf: must be finite"
    );
    assert_eq!(
        refused(&|s| {
            s.arms[0].share = Some(deg(1.0));
            s.arms[1].share = Some(deg(1.0));
        }),
        "the given shares add up to 0.034906585 rad (2.0000°) but base.theta_final - \
         base.theta_start = 0.087266463 rad (5.0000°); reachable: base.theta_final in \
         [0.005664162 rad (0.3245°), 0.120839949 rad (6.9236°)]"
    );
    assert_eq!(
        refused(&|s| {
            for arm in &mut s.arms {
                arm.b4 = Some(20.0);
            }
        }),
        "mission: b4 = 20: constraint (23) -1 <= c <= 1 fails for every share of the base \
         rotation (at best max|c| = 19.542458 along the path); feasible b4 for mission: \
         [-0.849475, 0.849475] (paper's rule: 0.000000); with b4 free mission reaches shares \
         [-0.168393133 rad (-9.6482°), -0.119032082 rad (-6.8200°)]; with every b4 free, \
         reachable: base.theta_final in [0.005664162 rad (0.3245°), 0.120839949 rad (6.9236°)]\n\
         balance: b4 = 20: constraint (23) -1 <= c <= 1 fails for every share of the base \
         rotation (at best max|c| = 46.338957 along the path); feasible b4 for balance: \
         [-0.387849, 0.350658] (paper's rule: -0.008310); with b4 free balance reaches shares \
         [0.174057295 rad (9.9727°), 0.239872030 rad (13.7437°)]; with every b4 free, \
         reachable: base.theta_final in [0.005664162 rad (0.3245°), 0.120839949 rad (6.9236°)]"
    );

    let exact = paper_spec(PlanningModel::Exact, deg(6.0));
    assert_eq!(
        message(&robot, &exact),
        "base.theta_final = 0.104719755 rad (6.0000°): out of reach of the exact model of the \
         robot; reachable: base.theta_final in [0.018006838 rad (1.0317°), 0.092905844 rad \
         (5.3231°)] with the paper's polynomials (the paper's simplified model would claim \
         [0.005664162 rad (0.3245°), 0.120839949 rad (6.9236°)])"
    );
    let mut given_share = paper_spec(PlanningModel::Exact, deg(5.0));
    given_share.arms[0].share = Some(deg(-7.0));
    assert_eq!(
        message(&robot, &given_share),
        "mission: a given share: planning model 2 (exact) chooses the split of the base \
         rotation itself; let it (split_auto = true) or plan with the paper's model \
         (planning_model = 1)"
    );

    let mut on_elbow = robot.clone();
    on_elbow.arms[1].joints[1].link.cm[0] = 0.0;
    assert!(message(&on_elbow, &ok).ends_with(
        "must be finite and > 0 (Δ3 = 0 when balance.l[2] = 0: the planner needs the \
             link-2 CM off the elbow)"
    ));
}

/// The initialization log names the reachable final attitude and the exact planning model as
/// the FMU's variables.
#[test]
fn the_log_reads_as_before_in_the_fmus_names() {
    let robot = crate::robot::tests::paper();
    let exact = plan(&robot, &paper_spec(PlanningModel::Exact, deg(5.0))).unwrap();
    let log = summary(&robot, &exact);
    let (arms, reach) = log
        .split_once("\nreachable")
        .expect("the reach after the arms");
    assert!(arms.starts_with("mission: Δ0..Δ3 = 0.400000, 0.076133, 0.025491, 0.014141; b4 ="));
    assert_eq!(
        reach,
        " base.theta_final: [0.005664162 rad (0.3245°), 0.120839949 rad (6.9236°)] \
         ([0.005664162 rad (0.3245°), 0.120839949 rad (6.9236°)] at the b4 used) in the paper's \
         model;\nexact model (planning_model = 2): reachable base.theta_final [0.018006838 rad \
         (1.0317°), 0.092905844 rad (5.3231°)]; nominal rotation 0.112843739 rad (6.4655°) for \
         the target; exact final attitude 0.087266463 rad (5.0000°) (14 segments)"
    );
}

/// Every parameter and setting a message of the planner names is a variable of the planner
/// FMU (a variable renamed in the declarations but not in the names shows here).
#[test]
fn every_name_in_the_planners_messages_is_a_variable() {
    let robot = crate::robot::tests::paper();
    let declared: Vec<String> = declarations(&robot).into_iter().map(|d| d.name).collect();
    let names = FmiNames(&robot);
    let mut parameters = vec![
        Parameter::Duration,
        Parameter::TStart,
        Parameter::BaseThetaStart,
        Parameter::BaseThetaFinal,
    ];
    for arm in 0..robot.arms.len() {
        for link in 1..=2 {
            parameters.push(Parameter::ThetaStart(arm, link));
            parameters.push(Parameter::ThetaFinal(arm, link));
        }
        parameters.extend([Parameter::B4(arm), Parameter::Share(arm)]);
    }
    for parameter in parameters {
        let name = names.parameter(parameter);
        assert!(declared.contains(&name), "{parameter:?}: {name}");
    }
    for setting in [Setting::SplitAuto, Setting::PaperModel, Setting::ExactModel] {
        let assignment = names.setting(setting);
        let (name, _) = assignment.split_once(" = ").expect("an assignment");
        assert!(
            declared.iter().any(|d| d == name),
            "{setting:?}: {assignment}"
        );
    }
}
