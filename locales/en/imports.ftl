## The manager's import pages: /imports (the upload form, its report and the history) and
## /imports/ID (one import and its rejected rows). English only for now.

## The upload form: /imports.
imports-title = Imports
imports-files = Files to import
# { $mb } is the most megabytes one upload may hold.
imports-files-hint = CSV, XLSX, XLS or ODS — tray check-ins, yield estimates, worker lists, field maps or timesheets; several at once, up to { $mb } MB in all. A file that was imported before changes nothing.
imports-kind = What the files hold
imports-encoding = Text encoding of CSV files
imports-encoding-hint = Choose one when names come out wrong (a worker list from a Polish or Czech office is often Windows-1250). A file that starts with a byte order mark is read as it says.
imports-replace = Replace the stored rows of the dates these files cover (for a corrected file)
# The two buttons: store the files, or only read them and report.
imports-import = Import
imports-check-first = Check first
imports-check-hint = "Check first" reads the files and reports the header row, the encoding, the date format and weight unit it took and the rejected rows — and stores nothing.
imports-check-heading = Check — nothing was stored
imports-check-again = Choose the files again and press Import to store them.
imports-report = Report
imports-history = History
imports-no-older = No older imports.
imports-none = Nothing has been imported yet.
imports-history-pages = History pages
imports-newest = Newest imports
imports-older = Older imports
imports-tokens-heading = API tokens
# Followed by a link, imports-tokens-people, and a full stop.
imports-tokens = The packhouse's nightly push needs an API token: make one, or revoke one, on the
imports-tokens-people = People page

## One file's report, after an upload.
# { $error } says why the file was refused.
imports-not-imported = Not imported: { $error }
# "Already imported as import #3; nothing changed." The link's text is imports-import-link.
imports-already = Already imported
imports-already-as = as
imports-import-link = import #{ $id }
imports-nothing-changed = ; nothing changed.
imports-would-accept = { $count } would be accepted
imports-read-as = How the file was read
imports-more-rejects = { $count ->
    [one] … and { $count } more rejected row.
   *[other] … and { $count } more rejected rows.
}
imports-more-rejects-page = { $count ->
    [one] … and { $count } more rejected row on the import's page.
   *[other] … and { $count } more rejected rows on the import's page.
}

## The counts of an import (the report and /imports/ID).
imports-rows-read = { $count ->
    [one] { $count } row read
   *[other] { $count } rows read
}
imports-accepted = { $count } accepted
imports-duplicates = { $count ->
    [one] { $count } duplicate
   *[other] { $count } duplicates
}
imports-rejected = { $count } rejected
imports-replaced = { $count } replaced

## The history table.
imports-history-table = Import history
imports-col-import = Import
imports-col-file = File
imports-col-kind = Kind
imports-col-started = Started
imports-col-read = Read
imports-col-accepted = Accepted
imports-col-duplicates = Duplicates
imports-col-rejected = Rejected
imports-col-replaced = Replaced
# After the kind of an import that replaced the dates it covered.
imports-replace-mark = (replace)

## One import: /imports/ID.
# { $id } is the import's number.
imports-import-title = Import #{ $id }
imports-import-heading = Import #{ $id }: { $file }
# After the kind of file: "Tray check-ins, replacing the dates it covers, started …".
imports-replacing = replacing the dates it covers
# { $time } is when it started: 2026-05-04 21:03:11 UTC.
imports-started = started { $time }
imports-no-rejects = No row was rejected.
# { $shown } of the { $count } rejected rows are listed.
imports-first-rejects = The first { $shown } of { $count } rejected rows.
imports-who = Who did it
imports-back = Back to the imports

## The table of rejected rows.
imports-rejects-caption = Rejected rows, numbered as in the spreadsheet
imports-col-row = Row
imports-col-reason = Reason
imports-col-raw = Row as read
