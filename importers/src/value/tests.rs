use std::borrow::Cow;

use chrono::NaiveDate;

use super::dates::serial_date;
use super::*;

fn text(s: &str) -> Cell<'_> {
    Cell::text(Cow::Borrowed(s))
}

fn uk() -> Conventions {
    Conventions::default()
}

fn ymd(y: i32, m: u32, d: u32) -> NaiveDate {
    NaiveDate::from_ymd_opt(y, m, d).unwrap()
}

#[test]
fn iso_uk_paper_and_serial_dates_all_read_as_the_same_day() {
    for written in [
        "2020-05-04",
        "04/05/2020",
        "4/5/2020",
        "2020 - 05 - 04",
        "04.05.2020",
        "04/05/20",
        "43955",
    ] {
        assert_eq!(
            date(&text(written), &uk()),
            Ok(ymd(2020, 5, 4)),
            "{written}"
        );
    }
    assert_eq!(date(&Cell::Number(43955.0), &uk()), Ok(ymd(2020, 5, 4)));
}

#[test]
fn a_custom_date_format_reads_us_dates() {
    let us = Conventions {
        date_format: Some("%m/%d/%Y".into()),
        ..uk()
    };
    assert_eq!(date(&text("05/04/2020"), &us), Ok(ymd(2020, 5, 4)));
    assert_eq!(date(&text("2020-05-04"), &us), Ok(ymd(2020, 5, 4)));
}

#[test]
fn an_impossible_date_is_named_as_written() {
    assert_eq!(
        date(&text("31/02/2021"), &uk()),
        Err("date 31/02/2021 does not exist".into())
    );
    assert_eq!(
        date(&text("2021 - 13 - 01"), &uk()),
        Err("date 2021 - 13 - 01 does not exist".into())
    );
}

#[test]
fn text_that_is_no_date_is_quoted() {
    assert_eq!(
        date(&text("tomorrow"), &uk()),
        Err("date 'tomorrow' is not a date (use YYYY-MM-DD or DD/MM/YYYY)".into())
    );
    assert_eq!(date(&Cell::Empty, &uk()), Err("no date".into()));
}

#[test]
fn times_read_in_every_written_form() {
    let t = 7 * 3600 + 36 * 60 + 44;
    for written in [
        "07:36:44",
        "7:36:44",
        "07:36:44.250",
        "7:36:44 am",
        "PT07H36M44S",
    ] {
        assert_eq!(time(&text(written)), Ok(t), "{written}");
    }
    assert_eq!(time(&text("07:36")), Ok(t - 44));
    assert_eq!(time(&text("7:36 PM")), Ok(t - 44 + 12 * 3600));
    assert_eq!(time(&text("12:00 am")), Ok(0));
    assert_eq!(time(&Cell::Number(0.5)), Ok(43_200));
    assert_eq!(time(&text("0.25")), Ok(21_600));
}

#[test]
fn an_impossible_time_is_named_as_written() {
    assert_eq!(
        time(&text("25:61")),
        Err("time 25:61 is not a time of day".into())
    );
    assert_eq!(
        time(&text("24:00")),
        Err("time 24:00 is not a time of day".into())
    );
    assert_eq!(
        time(&text("noon")),
        Err("time 'noon' is not a time (use HH:MM or HH:MM:SS)".into())
    );
    assert_eq!(time(&Cell::Empty), Err("no time".into()));
}

#[test]
fn timestamps_carry_date_and_time() {
    let expected = (ymd(2020, 5, 4), 7 * 3600 + 36 * 60 + 44);
    for written in [
        "2020-05-04 07:36:44",
        "2020-05-04T07:36:44",
        "2020-05-04T07:36:44Z",
        "04/05/2020 07:36:44",
        "2020 - 05 - 04 07:36:44",
    ] {
        assert_eq!(timestamp(&text(written), &uk()), Ok(expected), "{written}");
    }
    let serial = 43955.0 + f64::from(expected.1) / 86_400.0;
    assert_eq!(timestamp(&Cell::Number(serial), &uk()), Ok(expected));
    assert_eq!(
        timestamp(&text("2020-05-04"), &uk()),
        Err("timestamp 2020-05-04 has no time of day".into())
    );
    assert_eq!(
        timestamp(&text("2020-05-04 25:61"), &uk()),
        Err("time 25:61 is not a time of day".into())
    );
}

#[test]
fn a_custom_format_timestamp_splits_at_the_last_space() {
    let us = Conventions {
        date_format: Some("%b %d %Y".into()),
        ..uk()
    };
    assert_eq!(
        timestamp(&text("May 04 2020 07:36"), &us),
        Ok((ymd(2020, 5, 4), 7 * 3600 + 36 * 60))
    );
}

#[test]
fn weights_convert_to_whole_grams() {
    let g = WeightUnit::Grams;
    assert_eq!(weight_g(&text("4000"), g, &uk()), Ok(4000));
    assert_eq!(weight_g(&text("4,000"), g, &uk()), Ok(4000));
    assert_eq!(
        weight_g(&text("4.2"), WeightUnit::Kilograms, &uk()),
        Ok(4200)
    );
    assert_eq!(weight_g(&text("4.2 kg"), g, &uk()), Ok(4200));
    assert_eq!(weight_g(&text("9"), WeightUnit::Pounds, &uk()), Ok(4082));
    assert_eq!(weight_g(&Cell::Number(3999.6), g, &uk()), Ok(4000));
    let comma = Conventions {
        decimal_comma: true,
        ..uk()
    };
    assert_eq!(
        weight_g(&text("4,25"), WeightUnit::Kilograms, &comma),
        Ok(4250)
    );
}

#[test]
fn bad_weights_get_plain_reasons() {
    let g = WeightUnit::Grams;
    assert_eq!(
        weight_g(&text("-400"), g, &uk()),
        Err("weight -400 g is not positive".into())
    );
    assert_eq!(
        weight_g(&text("0"), g, &uk()),
        Err("weight 0 g is not positive".into())
    );
    assert_eq!(
        weight_g(&text("60000"), g, &uk()),
        Err("weight 60000 g is over the 50 kg limit for one tray".into())
    );
    assert_eq!(
        weight_g(&text("60"), WeightUnit::Kilograms, &uk()),
        Err("weight 60 kg is over the 50 kg limit for one tray".into())
    );
    assert_eq!(weight_g(&text("50000"), g, &uk()), Ok(50_000));
    assert_eq!(
        weight_g(&text("abc"), g, &uk()),
        Err("weight 'abc' is not a number".into())
    );
    assert_eq!(
        weight_g(&text("4,2"), g, &uk()),
        Err("weight '4,2' is not a number".into())
    );
    assert_eq!(
        weight_g(&text("inf"), g, &uk()),
        Err("weight 'inf' is not a number".into())
    );
    assert_eq!(weight_g(&Cell::Empty, g, &uk()), Err("no weight".into()));
}

#[test]
fn yields_allow_zero_but_not_negative() {
    let kg = WeightUnit::Kilograms;
    assert_eq!(yield_g(&text("0"), kg, &uk()), Ok(0));
    assert_eq!(yield_g(&text("812.5"), kg, &uk()), Ok(812_500));
    assert_eq!(
        yield_g(&text("-5"), kg, &uk()),
        Err("estimated yield -5 kg is negative".into())
    );
}

#[test]
fn availability_reads_yes_no_marks_and_blank_as_no() {
    for yes in ["yes", "Y", "TRUE", "1", "x", "X", "✓"] {
        assert_eq!(available(&text(yes)), Ok(true), "{yes}");
    }
    for no in ["no", "N", "false", "0", "-"] {
        assert_eq!(available(&text(no)), Ok(false), "{no}");
    }
    assert_eq!(available(&Cell::Empty), Ok(false));
    assert_eq!(available(&Cell::Bool(true)), Ok(true));
    assert_eq!(
        available(&text("maybe")),
        Err("available 'maybe' is not yes or no".into())
    );
}

#[test]
fn weeks_are_iso_weeks_or_any_day_of_the_week() {
    let monday = ymd(2021, 5, 3);
    assert_eq!(week(&text("2021-W18"), &uk()), Ok(Some(monday)));
    assert_eq!(week(&text("06/05/2021"), &uk()), Ok(Some(monday)));
    assert_eq!(week(&Cell::Empty, &uk()), Ok(None));
    assert_eq!(find_iso_week("workers_week_2021-w18.csv"), Some(monday));
    assert_eq!(find_iso_week("workers.csv"), None);
    assert!(week(&text("soon"), &uk()).is_err());
}

#[test]
fn fruits_we_do_not_grow_are_named() {
    assert_eq!(fruit(&text("Strawberries")), Ok(Fruit::Strawberry));
    assert_eq!(
        fruit(&text("banana")),
        Err("fruit 'banana' is not one we grow (strawberry, raspberry, blackberry, cherry)".into())
    );
}

#[test]
fn geometry_must_be_positive_and_rows_whole() {
    assert_eq!(positive_count(&text("24"), "rows"), Ok(24));
    assert_eq!(
        positive_count(&text("12.5"), "rows"),
        Err("rows '12.5' is not a whole number".into())
    );
    assert_eq!(
        positive_count(&text("0"), "rows"),
        Err("rows 0 is not positive".into())
    );
    assert_eq!(
        positive_metres(&text("-3"), "row length"),
        Err("row length -3 m is not positive".into())
    );
    assert_eq!(positive_metres(&text("1.5"), "row spacing"), Ok(1.5));
}

#[test]
fn stations_are_x_y_pairs() {
    assert_eq!(
        stations(&text("0:0; 50.5:10")),
        Ok(vec![(0.0, 0.0), (50.5, 10.0)])
    );
    assert_eq!(stations(&Cell::Empty), Ok(vec![]));
    assert_eq!(
        stations(&text("0:0;x")),
        Err("stations '0:0;x' is not a list of x:y pairs in metres".into())
    );
}

#[test]
fn numbers_refuse_anything_but_plain_decimals() {
    assert_eq!(number("1,234,567.5", false), Some(1_234_567.5));
    assert_eq!(number("4.00E+03", false), Some(4000.0));
    assert_eq!(number("-0.5", false), Some(-0.5));
    for bad in [
        "", "-", ".", "1,23", "12,3456", "NaN", "1e", "1.2.3", "0x10", "1e999",
    ] {
        assert_eq!(number(bad, false), None, "{bad}");
    }
}

#[test]
fn serials_before_march_1900_are_not_dates() {
    assert_eq!(serial_date(61.0), Some(ymd(1900, 3, 1)));
    assert_eq!(serial_date(12.0), None);
    assert_eq!(serial_time(0.999_999_9), Some(86_399));
}
