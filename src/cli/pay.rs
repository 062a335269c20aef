//! The pay-rate flags of the commands that compute the top-up cost (`plan`, `evaluate`): each
//! replaces one of the farm's stored rates (the Settings page) for this run only.

use clap::Args;
use importers::Fruit;

use crate::db::{Db, settings};
use crate::error::{Error, Result};
use crate::planning::PayRates;

/// Pay rates for this run instead of the stored ones.
#[derive(Debug, Args)]
pub struct PayArgs {
    /// The hourly minimum wage in pounds, e.g. `12.21` [default: the stored setting, else
    /// the UK National Living Wage from 1 April 2024, 11.44].
    #[arg(long, value_name = "POUNDS")]
    pub minimum_wage_per_h: Option<f64>,
    /// A fruit's piece rate in pounds per kg, e.g. `strawberry=0.85` (repeatable)
    /// [default: the stored setting, else strawberry 0.80, raspberry 2.00, blackberry 1.80,
    /// cherry 1.10].
    #[arg(long, value_name = "FRUIT=POUNDS", value_parser = parse_piece_rate)]
    pub piece_rate_per_kg: Vec<(Fruit, f64)>,
}

fn parse_piece_rate(text: &str) -> std::result::Result<(Fruit, f64), String> {
    let (fruit, rate) = text
        .split_once('=')
        .ok_or_else(|| format!("'{text}': write FRUIT=POUNDS, e.g. strawberry=0.85"))?;
    let fruit = Fruit::parse(fruit).ok_or_else(|| {
        format!("'{text}': '{fruit}' is not a fruit: strawberry, raspberry, blackberry or cherry")
    })?;
    let rate = rate
        .trim()
        .parse()
        .map_err(|_| format!("'{text}': the rate must be a number of pounds per kg"))?;
    Ok((fruit, rate))
}

impl PayArgs {
    /// `stored` with the rates these flags give replaced; rates with a problem are
    /// [`Error::Invalid`].
    pub fn over(&self, stored: &PayRates) -> Result<PayRates> {
        let mut pay = stored.clone();
        if let Some(wage) = self.minimum_wage_per_h {
            pay.minimum_wage_per_h = wage;
        }
        for &(fruit, rate) in &self.piece_rate_per_kg {
            pay.piece_rate_per_kg[fruit.index()] = rate;
        }
        match pay.problem() {
            Some(problem) => Err(Error::Invalid(problem)),
            None => Ok(pay),
        }
    }

    /// The farm's stored pay rates with these flags' replacements.
    pub async fn read(&self, db: &Db) -> Result<PayRates> {
        self.over(&settings::pay_rates(db).await?)
    }
}
